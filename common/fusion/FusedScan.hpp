#pragma once
// One completed scan for thermolio/cloud, as the fusion pipeline hands it out (common/fusion/FusionPipeline).
#include <cstddef>

#include "common/codec/ThermalCloud.hpp"
#include "common/lio/LioState.hpp"

namespace thermolio::fusion {

struct FusedScan {
  lio::LioState state;        // at the scan end (stamp, pose)
  codec::ThermalCloud cloud;  // painted points with temperature, or every point without (FusionPipeline.hpp)
  std::size_t scan_points = 0;  // points the scan had
};

}  // namespace thermolio::fusion
