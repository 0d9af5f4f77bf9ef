#pragma once
// A StaticCapture from an MCAP recording's raw topics (thermolio-sim --record, thermolio-record --raw, the
// daemon's calib-capture): raw/lidar packets in the window parsed with common/livox into LiDAR-frame
// points, raw/thermal frames averaged to a mean DN image, converted to degC with the rig's radiometric
// model (blackbody-equivalent temperature: the edge detector needs contrast, not emissivity-corrected
// values).
#include <stdexcept>
#include <string>

#include "common/calib/capture/CaptureConfig.hpp"
#include "common/calib/capture/StaticCapture.hpp"
#include "common/radiometry/RadiometricParameters.hpp"

namespace thermolio::calib {

// The recording cannot make a capture: no raw/lidar or raw/thermal in the window, too short, frames of
// differing sizes. what() names the file and what is missing.
class CaptureError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws CaptureError (see above), mcap::McapError when the file cannot be read, std::invalid_argument
// for an invalid config or radiometry. Malformed messages are skipped and counted in the log.
StaticCapture capture_from_recording(const std::string& mcap_path, const radiometry::RadiometricParameters& radiometry,
                                     const CaptureConfig& config = {});

}  // namespace thermolio::calib
