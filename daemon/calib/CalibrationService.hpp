#pragma once
// The daemon's calibration verbs (issue 6 §4) over the store, the thermolio/calibration publisher and the
// raw capture:
//   calib-show                               the rig in force (revision, provenance, rig_yaml), the previous
//                                            revision, what the fusion fuses with, the last capture
//   calib-apply rig_yaml=... [by=CLIENT]     validate, check against the running sensors, bump the revision,
//                                            keep the previous file, write atomically, publish, fusion at
//                                            once. rig_yaml may come in several arguments of that name (each
//                                            at most the command server's 4096 characters), joined in order
//   calib-rollback [by=CLIENT]               the previous rig back in force, as a new revision
//   calib-capture procedure=P duration_s=S   record the raw streams for S s into an MCAP (replies at once)
//   calib-capture-status                     the capture's progress, then its counts, stamps, file and, with
//                                            a registered solver (CaptureSolvers.hpp), the solution
//   calib-accept-online [by=CLIENT]          the rig the online refinement proposed (calibration.online,
//                                            OnlineRefinementStage) put in force, as calib-apply would
// Whatever is refused (malformed YAML, unknown keys, another image size, a huge or hostile argument, a
// capture while one runs) is an error reply naming what was wrong; the calibration in force stays.
//
// Thread-safety: the verbs run on the command thread, the capture's end on the capture thread; one lock.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "common/dds/Participant.hpp"
#include "common/rig/RigCalibration.hpp"
#include "daemon/calib/CalibrationStore.hpp"
#include "daemon/calib/CaptureSolvers.hpp"
#include "daemon/calib/RawCapture.hpp"
#include "daemon/calib/RigCompatibility.hpp"
#include "daemon/commands/CommandDispatcher.hpp"

namespace thermolio::daemon {

class CalibrationPublisher;

struct CalibrationServiceConfig {
  CalibrationStoreConfig store;
  bool rig_file_configured = false;  // rig.file was set (else the store's file is not read at the next start)
  RunningSensors running;
  std::filesystem::path capture_directory;  // captures go here (output.directory/calibration-captures)
  bool raw_published = false;               // raw.publish: what a capture records
  double max_capture_duration_s = 600.0;
  uint64_t max_capture_bytes = 8ull << 30;
  std::size_t max_rig_yaml_parts = 64;  // the command server's argument count bound

  // Throws std::invalid_argument naming the field.
  void validate() const;
};

// What the rest of the daemon does on a change; set once the stages are built (set_hooks).
struct CalibrationHooks {
  // Called under the service's lock with the rig just put in force: hand it to the fusion. Throws to refuse
  // (the change is then undone on disk and in memory).
  std::function<void(const rig::RigCalibration&)> on_change;
  // Extra fields for calib-show (e.g. the fusion's revision, the LIO's T_imu_lidar note).
  std::function<nlohmann::json()> consumers;
  // Whether acquisition runs (a capture of a stopped rig records nothing).
  std::function<bool()> sensors_running;
};

// A T_cam_lidar the online refinement found (daemon/calib/OnlineRefinementStage), held until accepted.
struct OnlineProposal {
  Eigen::Isometry3d T_cam_lidar = Eigen::Isometry3d::Identity();
  std::string summary;           // becomes the provenance's source
  nlohmann::json details;        // correction, sigmas, views, for calib-show
  int64_t based_on_revision = 0;  // the revision in force it corrects
};

class CalibrationService {
 public:
  // Publishes `in_force` on thermolio/calibration right away. `previous`: the rig kept from an earlier
  // change.
  CalibrationService(dds::Participant& participant, std::string device_id, CalibrationServiceConfig config,
                     rig::RigCalibration in_force, std::optional<rig::RigCalibration> previous,
                     const CaptureSolvers& solvers);
  ~CalibrationService();
  CalibrationService(const CalibrationService&) = delete;
  CalibrationService& operator=(const CalibrationService&) = delete;

  void set_hooks(CalibrationHooks hooks);
  void register_commands(CommandDispatcher& dispatcher);

  rig::RigCalibration in_force() const;

  CommandResult show(const CommandRequest&);
  CommandResult apply(const CommandRequest&);
  CommandResult rollback(const CommandRequest&);
  CommandResult capture(const CommandRequest&);
  CommandResult capture_status(const CommandRequest&);
  CommandResult accept_online(const CommandRequest&);

  // The online refinement's result (any thread): held for calib-accept-online, or with `apply` put in force
  // at once by "calibration.online". A proposal for a revision no longer in force is dropped.
  void offer_online(OnlineProposal proposal, bool apply);

 private:
  struct CaptureRun;
  CommandResult put_in_force(const std::function<const rig::RigCalibration&()>& change,
                             const std::string& what);
  void publish_locked();
  void capture_finished(CaptureRun& run, const RawCaptureProgress& progress);
  nlohmann::json capture_json_locked() const;

  dds::Participant& participant_;
  std::string device_id_;
  CalibrationServiceConfig config_;
  const CaptureSolvers& solvers_;
  std::unique_ptr<CalibrationPublisher> publisher_;
  mutable std::mutex mutex_;
  CalibrationStore store_;
  CalibrationHooks hooks_;
  uint64_t captures_started_ = 0;
  std::optional<OnlineProposal> online_proposal_;
  std::unique_ptr<CaptureRun> capture_;  // the latest capture (running or finished); destroyed first
};

}  // namespace thermolio::daemon
