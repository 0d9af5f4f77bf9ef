#pragma once
// `thermolio-calib radiometric --live`: the daemon records its raw streams for the blackbody series through
// its calib-capture verb (daemon/calib, README there), through thermolio-calib's rig connection
// (clients/calib/rig RigConnection: device selection as thermolio-ctl); the returned MCAP is then analysed
// like --recording. The daemon writes the file on ITS machine and replies with the path: the analysis reads
// it from here, so this works where the daemon's output folder is readable (the same machine, or a shared
// mount at the same path).
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "clients/calib/rig/RigConnection.hpp"

namespace thermolio::calib_cli {

// The daemon refused the capture, or it failed, or did not finish in time: the daemon's message.
class LiveCaptureFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LiveCaptureResult {
  std::string device_id;
  std::string rig_yaml;   // the rig in force when the capture started (calib-show)
  std::string file;       // as the daemon named it
  nlohmann::json status;  // the last calib-capture-status payload (counts, stamps, bytes)
};

// Reads the rig in force (calib-show), asks for `duration_s` of capture (procedure radiometric; the daemon takes 0 < S <= 600) and polls its status
// every 0.5 s, with progress on stderr, until it is done. Throws RigUnreachable (no rig, no reply) or
// LiveCaptureFailed.
LiveCaptureResult capture_on_rig(const RigConnectionOptions& rig_options, double duration_s);

}  // namespace thermolio::calib_cli
