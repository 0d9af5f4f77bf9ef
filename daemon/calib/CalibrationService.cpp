#include "daemon/calib/CalibrationService.hpp"

#include <spdlog/spdlog.h>

#include <charconv>
#include <cmath>
#include <stdexcept>

#include "common/util/Time.hpp"
#include "daemon/calib/CalibrationPublisher.hpp"

namespace thermolio::daemon {

namespace {

nlohmann::json provenance_json(const rig::RigCalibration& rig) {
  const rig::CalibrationProvenance& p = rig.calibration;
  nlohmann::json j{{"revision", p.revision},
                   {"source", p.source},
                   {"applied_by", p.applied_by},
                   {"applied_utc", p.applied_utc},
                   {"replaces_revision", nullptr}};
  if (p.replaces_revision >= 0) j["replaces_revision"] = p.replaces_revision;
  return j;
}

// A number as a person or a script writes it, nothing else ("15", "2.5"; not "15s", "nan", "1e400").
std::optional<double> parse_number(const std::string& text) {
  double v = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string argument(const CommandRequest& r, const std::string& key, const std::string& fallback = "") {
  for (const auto& [k, v] : r.arguments) {
    if (k == key) return v;
  }
  return fallback;
}

bool same_transform(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff() == 0.0;
}

}  // namespace

struct CalibrationService::CaptureRun {
  uint64_t id = 0;
  std::string procedure;
  std::filesystem::path file;
  double duration_s = 0;
  int64_t started_ns = 0;
  int64_t revision = 0;             // in force when it started
  std::string state = "recording";  // recording, solving, done, failed
  std::string error;
  std::optional<RawCaptureProgress> final;
  std::optional<CaptureSolution> solution;
  std::unique_ptr<RawCapture> capture;
};

void CalibrationServiceConfig::validate() const {
  store.validate();
  if (capture_directory.empty())
    throw std::invalid_argument("calibration: capture_directory must not be empty");
  if (!(max_capture_duration_s > 0) || !std::isfinite(max_capture_duration_s)) {
    throw std::invalid_argument("calibration: max_capture_duration_s must be positive");
  }
  if (max_rig_yaml_parts == 0) throw std::invalid_argument("calibration: max_rig_yaml_parts must be > 0");
}

CalibrationService::CalibrationService(dds::Participant& participant, std::string device_id,
                                       CalibrationServiceConfig config, rig::RigCalibration in_force,
                                       std::optional<rig::RigCalibration> previous,
                                       const CaptureSolvers& solvers)
    : participant_(participant),
      device_id_(std::move(device_id)),
      config_(std::move(config)),
      solvers_(solvers),
      publisher_(std::make_unique<CalibrationPublisher>(participant, device_id_)),
      store_(config_.store, std::move(in_force), std::move(previous)) {
  config_.validate();
  std::lock_guard lock(mutex_);
  publish_locked();
  spdlog::info(
      "calibration: revision {} in force ({}), changes written to {}{}", store_.revision(),
      store_.in_force().calibration.source.empty() ? "no provenance" : store_.in_force().calibration.source,
      config_.store.rig_path.string(),
      store_.previous()
          ? ", previous revision " + std::to_string(store_.previous()->calibration.revision) + " kept"
          : "");
}

CalibrationService::~CalibrationService() {
  // The capture thread takes mutex_ when it ends: join it without holding the lock.
  std::unique_ptr<CaptureRun> run;
  {
    std::lock_guard lock(mutex_);
    run = std::move(capture_);
  }
  run.reset();
}

void CalibrationService::set_hooks(CalibrationHooks hooks) {
  std::lock_guard lock(mutex_);
  hooks_ = std::move(hooks);
}

void CalibrationService::register_commands(CommandDispatcher& d) {
  d.add("calib-show", {}, "calib-show", [this](const CommandRequest& r) { return show(r); });
  d.add("calib-apply", {"rig_yaml", "by"}, "calib-apply rig_yaml=YAML [rig_yaml=MORE ...] [by=CLIENT]",
        [this](const CommandRequest& r) { return apply(r); });
  d.add("calib-rollback", {"by"}, "calib-rollback [by=CLIENT]",
        [this](const CommandRequest& r) { return rollback(r); });
  d.add("calib-capture", {"procedure", "duration_s", "by"},
        "calib-capture procedure=extrinsic|intrinsic|radiometric duration_s=SECONDS",
        [this](const CommandRequest& r) { return capture(r); });
  d.add("calib-capture-status", {}, "calib-capture-status",
        [this](const CommandRequest& r) { return capture_status(r); });
  d.add("calib-accept-online", {"by"}, "calib-accept-online [by=CLIENT]",
        [this](const CommandRequest& r) { return accept_online(r); });
}

rig::RigCalibration CalibrationService::in_force() const {
  std::lock_guard lock(mutex_);
  return store_.in_force();
}

void CalibrationService::publish_locked() {
  try {
    publisher_->publish(store_.in_force(), util::now_ns());
  } catch (const std::exception& e) {
    spdlog::error("calibration: thermolio/calibration not published: {}", e.what());
  }
}

CommandResult CalibrationService::show(const CommandRequest&) {
  std::lock_guard lock(mutex_);
  const rig::RigCalibration& rig = store_.in_force();
  nlohmann::json j{{"revision", rig.calibration.revision},
                   {"version", calibration_version(rig)},
                   {"provenance", provenance_json(rig)},
                   {"rig_file", config_.store.rig_path.string()},
                   {"rig_file_configured", config_.rig_file_configured},
                   {"previous_file", config_.store.previous_path().string()},
                   {"previous_revision", nullptr},
                   {"rig_yaml", rig.to_yaml()},
                   {"capture", capture_json_locked()},
                   {"solvers", solvers_.registered()}};
  if (store_.previous()) j["previous_revision"] = store_.previous()->calibration.revision;
  j["online_proposal"] = nullptr;
  if (online_proposal_) {
    j["online_proposal"] = {{"summary", online_proposal_->summary},
                            {"based_on_revision", online_proposal_->based_on_revision},
                            {"details", online_proposal_->details}};
  }
  if (hooks_.consumers) {
    const nlohmann::json consumers = hooks_.consumers();
    for (const auto& [key, value] : consumers.items()) j[key] = value;
  }
  return CommandResult::success(
      "calibration revision " + std::to_string(rig.calibration.revision) + " in force" +
          (rig.calibration.source.empty() ? "" : " (" + rig.calibration.source + ")"),
      j.dump());
}

CommandResult CalibrationService::put_in_force(const std::function<const rig::RigCalibration&()>& change,
                                               const std::string& what) {
  std::lock_guard lock(mutex_);
  const rig::RigCalibration before = store_.in_force();
  const rig::RigCalibration* after = nullptr;
  try {
    after = &change();
  } catch (const CalibrationRefused& e) {
    spdlog::warn("calibration: {} refused, revision {} stays in force: {}", what, store_.revision(),
                 e.what());
    return CommandResult::failure(what + " refused, revision " + std::to_string(store_.revision()) +
                                  " stays in force: " + e.what());
  }
  nlohmann::json notes = nlohmann::json::array();
  bool ok = true;
  std::string message = "calibration revision " + std::to_string(after->calibration.revision) +
                        " in force (replaces " + std::to_string(before.calibration.revision) +
                        "), written to " + config_.store.rig_path.string();
  if (hooks_.on_change) {
    try {
      hooks_.on_change(*after);
    } catch (const std::exception& e) {
      ok = false;
      notes.push_back(std::string("the fusion did not take it: ") + e.what());
    }
  }
  if (!same_transform(before.T_imu_lidar, after->T_imu_lidar)) {
    notes.push_back(
        "T_imu_lidar changed: the LIO keeps the extrinsic it started with until the daemon restarts "
        "(the fusion pairs the new T_cam_lidar with it)");
  }
  if (before.lidar.fixed_offset_s != after->lidar.fixed_offset_s ||
      before.camera.fixed_offset_s != after->camera.fixed_offset_s) {
    notes.push_back("fixed_offset_s changed: the time sync takes it at the next start");
  }
  if (!config_.rig_file_configured) {
    notes.push_back("rig.file is not set: start the daemon with --rig " + config_.store.rig_path.string() +
                    " to keep this calibration after a restart");
  }
  publish_locked();
  spdlog::info("calibration: {}: {}", what, message);
  for (const auto& n : notes) spdlog::info("calibration: {}", n.get<std::string>());
  nlohmann::json payload{{"revision", after->calibration.revision},
                         {"replaces_revision", before.calibration.revision},
                         {"version", calibration_version(*after)},
                         {"provenance", provenance_json(*after)},
                         {"rig_file", config_.store.rig_path.string()},
                         {"previous_file", config_.store.previous_path().string()},
                         {"notes", notes}};
  if (!ok) return CommandResult::failure(message + "; " + notes[0].get<std::string>());
  return CommandResult::success(message, payload.dump());
}

CommandResult CalibrationService::apply(const CommandRequest& r) {
  const std::string by = argument(r, "by", "calib-apply command");
  return put_in_force(
      [&]() -> const rig::RigCalibration& {
        std::string yaml;
        std::size_t parts = 0;
        for (const auto& [key, value] : r.arguments) {
          if (key != "rig_yaml") continue;
          if (++parts > config_.max_rig_yaml_parts) {
            throw CalibrationRefused("rig_yaml in more than " + std::to_string(config_.max_rig_yaml_parts) +
                                     " parts");
          }
          if (yaml.size() + value.size() > config_.store.max_rig_yaml_bytes) {
            throw CalibrationRefused("rig_yaml is larger than " +
                                     std::to_string(config_.store.max_rig_yaml_bytes) + " bytes");
          }
          yaml += value;
        }
        if (parts == 0) throw CalibrationRefused("calib-apply needs rig_yaml=YAML (the whole rig file)");
        return store_.apply(yaml, by, config_.running, util::now_ns());
      },
      "calib-apply");
}

CommandResult CalibrationService::rollback(const CommandRequest& r) {
  const std::string by = argument(r, "by", "calib-rollback command");
  return put_in_force([&]() -> const rig::RigCalibration& { return store_.rollback(by, util::now_ns()); },
                      "calib-rollback");
}

void CalibrationService::offer_online(OnlineProposal proposal, bool apply) {
  std::string yaml;
  {
    std::lock_guard lock(mutex_);
    if (proposal.based_on_revision != store_.revision()) {
      spdlog::info("calibration.online: a proposal for revision {} dropped, revision {} is in force now",
                   proposal.based_on_revision, store_.revision());
      return;
    }
    online_proposal_ = proposal;
    if (!apply) {
      spdlog::info("calibration.online: proposal held for calib-accept-online: {}", proposal.summary);
      return;
    }
  }
  const CommandResult r = accept_online(CommandRequest{"calib-accept-online", {{"by", "calibration.online"}}});
  if (!r.ok) spdlog::warn("calibration.online: not applied: {}", r.message);
}

CommandResult CalibrationService::accept_online(const CommandRequest& r) {
  const std::string by = argument(r, "by", "calib-accept-online command");
  return put_in_force(
      [&]() -> const rig::RigCalibration& {
        if (!online_proposal_) {
          throw CalibrationRefused("no online proposal is held (calibration.online.enabled, and calib-show's "
                                   "online_proposal)");
        }
        if (online_proposal_->based_on_revision != store_.revision()) {
          online_proposal_.reset();
          throw CalibrationRefused("the online proposal corrected a revision that is no longer in force");
        }
        rig::RigCalibration next = store_.in_force();
        next.T_cam_lidar = online_proposal_->T_cam_lidar;
        next.calibration.source = online_proposal_->summary;
        online_proposal_.reset();
        return store_.apply(next.to_yaml(), by, config_.running, util::now_ns());
      },
      "calib-accept-online");
}

CommandResult CalibrationService::capture(const CommandRequest& r) {
  const std::string procedure = argument(r, "procedure");
  if (!CaptureSolvers::is_procedure(procedure)) {
    return CommandResult::failure(
        "calib-capture: procedure must be extrinsic, intrinsic or radiometric, got '" +
        procedure.substr(0, 64) + "'");
  }
  const std::string duration_text = argument(r, "duration_s");
  const std::optional<double> duration = parse_number(duration_text);
  if (!duration || !(*duration > 0) || *duration > config_.max_capture_duration_s) {
    return CommandResult::failure("calib-capture: duration_s must be a number in (0, " +
                                  std::to_string(int(config_.max_capture_duration_s)) + "] s, got '" +
                                  duration_text.substr(0, 64) + "'");
  }
  if (!config_.raw_published) {
    return CommandResult::failure(
        "calib-capture records the raw topics, which this daemon does not publish: enable raw.publish "
        "(thermolio-daemon --raw)");
  }
  std::lock_guard lock(mutex_);
  if (hooks_.sensors_running && !hooks_.sensors_running()) {
    return CommandResult::failure("calib-capture: acquisition is not running (thermolio-ctl start first)");
  }
  if (capture_ && (capture_->state == "recording" || capture_->state == "solving")) {
    return CommandResult::failure("calib-capture: capture " + std::to_string(capture_->id) + " (" +
                                  capture_->procedure + ") is still " + capture_->state +
                                  "; see calib-capture-status");
  }
  auto run = std::make_unique<CaptureRun>();
  run->id = ++captures_started_;
  run->procedure = procedure;
  run->duration_s = *duration;
  run->started_ns = util::now_ns();
  run->revision = store_.revision();
  std::error_code ec;
  const std::filesystem::path folder = std::filesystem::absolute(config_.capture_directory, ec);
  run->file =
      (ec ? config_.capture_directory : folder) / ("capture-" + std::to_string(run->id) + "-" + procedure +
                                                   "-" + util::format_utc_compact(run->started_ns) + ".mcap");
  RawCaptureConfig rc;
  rc.path = run->file;
  rc.device_id = device_id_;
  rc.duration_s = *duration;
  rc.max_duration_s = config_.max_capture_duration_s;
  rc.max_bytes = config_.max_capture_bytes;
  CaptureRun* raw_run = run.get();
  // The previous capture (finished) goes; its thread has ended, so this does not wait.
  capture_.reset();
  try {
    run->capture = std::make_unique<RawCapture>(
        participant_, rc, [this, raw_run](const RawCaptureProgress& p) { capture_finished(*raw_run, p); });
  } catch (const std::exception& e) {
    return CommandResult::failure(std::string("calib-capture: ") + e.what());
  }
  capture_ = std::move(run);
  spdlog::info("calibration: capture {} ({}) for {} s into {}", capture_->id, procedure, *duration,
               capture_->file.string());
  return CommandResult::success("capture " + std::to_string(capture_->id) + " (" + procedure +
                                    ") recording for " + duration_text + " s into " + capture_->file.string(),
                                capture_json_locked().dump());
}

void CalibrationService::capture_finished(CaptureRun& run, const RawCaptureProgress& p) {
  const CaptureSolver* solver = solvers_.find(run.procedure);
  rig::RigCalibration in_force;
  {
    std::lock_guard lock(mutex_);
    run.final = p;
    std::string missing;
    if (p.state == RawCaptureProgress::State::Failed) {
      missing = p.error;
    } else if (run.procedure == "extrinsic" && p.lidar_packets == 0) {
      missing = "no raw/lidar packets recorded (is the LiDAR streaming?)";
    } else if (p.thermal_frames == 0) {
      missing = "no raw/thermal frames recorded (is the camera streaming?)";
    }
    if (!missing.empty()) {
      run.state = "failed";
      run.error = missing;
      spdlog::warn("calibration: capture {} failed: {}", run.id, missing);
      return;
    }
    if (!solver) {
      run.state = "done";
      return;
    }
    run.state = "solving";
    in_force = store_.in_force();
  }
  CaptureSolution solution;
  try {
    solution = (*solver)(run.file, in_force);
  } catch (const std::exception& e) {
    solution.ok = false;
    solution.verdict = std::string("the solver failed: ") + e.what();
  }
  std::lock_guard lock(mutex_);
  spdlog::info("calibration: capture {} solved ({}): {}", run.id, solution.ok ? "ok" : "refused",
               solution.verdict);
  run.solution = std::move(solution);
  run.state = "done";
}

nlohmann::json CalibrationService::capture_json_locked() const {
  if (!capture_) return nullptr;
  const CaptureRun& run = *capture_;
  const RawCaptureProgress p = run.final ? *run.final : run.capture->progress();
  nlohmann::json j{
      {"id", run.id},
      {"procedure", run.procedure},
      {"file", std::filesystem::absolute(run.file).string()},
      {"state", run.state},
      {"error", run.error},
      {"duration_s", run.duration_s},
      {"elapsed_s", p.elapsed_s},
      {"revision", run.revision},
      {"started_utc", util::format_utc(run.started_ns)},
      {"counts",
       {{"raw/lidar", p.lidar_packets}, {"raw/imu", p.imu_samples}, {"raw/thermal", p.thermal_frames}}},
      {"first_stamp_ns", p.first_stamp_ns},
      {"last_stamp_ns", p.last_stamp_ns},
      {"bytes", p.bytes},
      {"solver", solvers_.find(run.procedure) != nullptr},
      {"solution", nullptr}};
  if (run.solution) {
    const CaptureSolution& s = *run.solution;
    nlohmann::json result = nlohmann::json::parse(s.result_json, nullptr, false);
    j["solution"] = {{"ok", s.ok},
                     {"verdict", s.verdict},
                     {"result", result.is_discarded() ? nlohmann::json(s.result_json) : result},
                     {"proposed_rig_yaml", nullptr}};
    if (s.proposed_rig) {
      try {
        j["solution"]["proposed_rig_yaml"] = s.proposed_rig->to_yaml();
      } catch (const std::exception& e) {
        j["solution"]["verdict"] =
            s.verdict + " (the proposed rig is invalid: " + std::string(e.what()) + ")";
      }
    }
  }
  return j;
}

CommandResult CalibrationService::capture_status(const CommandRequest&) {
  std::lock_guard lock(mutex_);
  if (!capture_) return CommandResult::failure("calib-capture-status: no capture since the daemon started");
  const nlohmann::json j = capture_json_locked();
  return CommandResult::success("capture " + std::to_string(capture_->id) + " " + capture_->state, j.dump());
}

}  // namespace thermolio::daemon
