#pragma once
// A decoded thermal cloud (common/codec ThermalCloud) as a foxglove::PointCloud: one float32 field per
// column, packed point after point in this order: x, y, z, then temperature_c and intensity when the cloud
// has them, then (with all_attributes) every other column it has, named as in ThermalCloud (time_s,
// temperature_std_c, observations, ...). Foxglove's 3D panel colours by any of them ("Color by").
// The points stay in the frame they are in (pose = identity).
#include <string>

#include "clients/analyze/foxglove/FoxgloveMessages.hpp"
#include "common/codec/ThermalCloud.hpp"

namespace thermolio::analyze::foxglove {

PointCloud pack_point_cloud(const codec::ThermalCloud& cloud, int64_t stamp_ns, const std::string& frame_id,
                            bool all_attributes);

}  // namespace thermolio::analyze::foxglove
