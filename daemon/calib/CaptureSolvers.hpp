#pragma once
// The registration point for solving a calib-capture on the rig (issue 6 §4: "the daemon accumulates a
// static scene or frames and ships them, or solves on the rig"). The daemon records the raw streams into an
// MCAP (daemon/calib/RawCapture); when a solver is registered for the capture's procedure it runs on that
// file, after the capture, on the capture's thread, and its result is part of the capture's status. The
// proposed rig is never put in force by itself: the client applies it (calib-apply) after looking at it.
//
// Register before the Daemon is built (e.g. in daemon/main.cpp), for instance:
//   thermolio::daemon::capture_solvers().add("extrinsic", [](const std::filesystem::path& mcap,
//                                                            const thermolio::rig::RigCalibration& rig) {
//     CaptureSolution s;  // run common/calib's procedure on `mcap`, starting from `rig`
//     ...
//     return s;
//   });
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/rig/RigCalibration.hpp"

namespace thermolio::daemon {

struct CaptureSolution {
  bool ok = false;      // false: the procedure refused its result (the calibration in force stays)
  std::string verdict;  // one line for a person: "converged: 412 matches, 0.8 px RMS" / why refused
  std::string result_json = "{}";                   // the procedure's --json object
  std::optional<rig::RigCalibration> proposed_rig;  // the rig with the estimated part replaced (when ok)
};

// Solves one capture: the recording and the rig in force when the capture ended. May throw (reported as the
// capture's verdict). Runs on the capture thread: it may take long, other commands keep being answered.
using CaptureSolver =
    std::function<CaptureSolution(const std::filesystem::path& mcap, const rig::RigCalibration& in_force)>;

class CaptureSolvers {
 public:
  // The procedures calib-capture knows: "extrinsic", "intrinsic", "radiometric".
  static const std::vector<std::string>& procedures();
  static bool is_procedure(const std::string& name);

  // Throws std::invalid_argument for an unknown procedure or an empty function. Replaces an earlier one.
  void add(const std::string& procedure, CaptureSolver solver);
  // nullptr when none is registered for the procedure.
  const CaptureSolver* find(const std::string& procedure) const;
  std::vector<std::string> registered() const;

 private:
  std::map<std::string, CaptureSolver> solvers_;
};

// The daemon's solvers. Not synchronised: register before the Daemon is constructed.
CaptureSolvers& capture_solvers();

}  // namespace thermolio::daemon
