#pragma once
// The LIO results in the IDL's shapes (idl/thermolio.idl): Pose from a propagated state, the Cloud's
// ThermalCloud from a processed scan, the status enum. Pure functions, so the tests check them without DDS.
#include <cstdint>
#include <string>
#include <vector>

#include "common/codec/ThermalCloud.hpp"
#include "common/lio/Estimator.hpp"
#include "idl/thermolio.h"

namespace thermolio::daemon {

thermolio_msg_LioStatus to_message(lio::LioStatus status);

// A Pose whose strings point into `device_id` and `frame_id` (keep them alive until it is written).
// covariance: row-major 6x6 of [rotation (rad, world tangent), position (m)], as LioState holds it.
thermolio_msg_Pose pose_message(const lio::LioState& state, const std::string& device_id, const std::string& frame_id,
                                uint64_t sequence_number);

// A Cloud of `cloud` Draco-encoded as `draco`, stamped and placed (body -> world) by the state at the scan
// end, its flags from the cloud's attributes; its strings and draco point into the arguments (keep them
// alive until it is written). The LIO's and the fusion's clouds go out through here.
thermolio_msg_Cloud cloud_message(const lio::LioState& state, const codec::ThermalCloud& cloud,
                                  const std::vector<std::uint8_t>& draco, const std::string& device_id,
                                  const std::string& frame_id, uint64_t sequence_number);

// The deskewed world-frame points of a scan with their intensity and time (s, relative to the scan end,
// <= 0); no temperature (the fusion stage paints it). Non-finite points are left out.
codec::ThermalCloud cloud_of(const lio::ScanResult& result);

// body -> world at the scan end.
thermolio_msg_Transform transform_of(const lio::LioState& state);

}  // namespace thermolio::daemon
