#include "daemon/calib/CalibrationStore.hpp"

#include <spdlog/spdlog.h>

#include "common/util/Time.hpp"

namespace thermolio::daemon {

namespace {

// ISO 8601 to the second: what a person reads in the rig file.
std::string utc_seconds(int64_t stamp_ns) {
  std::string s = util::format_utc(stamp_ns);  // "2026-12-13T19:41:19.123Z"
  const auto dot = s.find('.');
  return dot == std::string::npos ? s : s.substr(0, dot) + "Z";
}

}  // namespace

void CalibrationStoreConfig::validate() const {
  if (rig_path.empty()) throw std::invalid_argument("calibration store: rig_path must not be empty");
  if (rig_path.filename().empty()) {
    throw std::invalid_argument("calibration store: rig_path '" + rig_path.string() + "' names no file");
  }
  if (max_rig_yaml_bytes < 1024)
    throw std::invalid_argument("calibration store: max_rig_yaml_bytes below 1024");
  if (max_applied_by_chars == 0)
    throw std::invalid_argument("calibration store: max_applied_by_chars must be > 0");
}

std::filesystem::path CalibrationStoreConfig::previous_path() const {
  return rig_path.string() + ".previous";
}

CalibrationStore::CalibrationStore(CalibrationStoreConfig config, rig::RigCalibration in_force,
                                   std::optional<rig::RigCalibration> previous)
    : config_(std::move(config)), in_force_(std::move(in_force)), previous_(std::move(previous)) {
  config_.validate();
  in_force_.validate("rig in force");
}

std::optional<rig::RigCalibration> CalibrationStore::load_previous(const CalibrationStoreConfig& config,
                                                                   std::string* problem) {
  const std::filesystem::path path = config.previous_path();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return std::nullopt;
  try {
    return rig::RigCalibration::load_file(path.string());
  } catch (const std::exception& e) {
    if (problem) *problem = e.what();
    return std::nullopt;
  }
}

void CalibrationStore::check_applied_by(const std::string& applied_by) const {
  if (applied_by.size() > config_.max_applied_by_chars) {
    throw CalibrationRefused("applied_by is " + std::to_string(applied_by.size()) + " characters, at most " +
                             std::to_string(config_.max_applied_by_chars) + " are accepted");
  }
}

const rig::RigCalibration& CalibrationStore::apply(const std::string& rig_yaml, const std::string& applied_by,
                                                   const RunningSensors& running, int64_t now_ns) {
  check_applied_by(applied_by);
  if (rig_yaml.empty()) throw CalibrationRefused("rig_yaml is empty");
  if (rig_yaml.size() > config_.max_rig_yaml_bytes) {
    throw CalibrationRefused("rig_yaml is " + std::to_string(rig_yaml.size()) + " bytes, at most " +
                             std::to_string(config_.max_rig_yaml_bytes) + " are accepted");
  }
  rig::RigCalibration next;
  try {
    next = rig::RigCalibration::from_yaml(rig_yaml, "rig_yaml");
  } catch (const std::exception& e) {
    throw CalibrationRefused(e.what());  // names the key (and the line of a syntax error)
  }
  if (const auto why = incompatibility(in_force_, next, running)) {
    throw CalibrationRefused("rig_yaml: not compatible with the running sensors: " + *why);
  }
  // What the file says produced it is kept; the rest of the provenance is the daemon's to state.
  const std::string source = next.calibration.source.empty() ? "calib-apply" : next.calibration.source;
  next.calibration = next_provenance(source, applied_by, now_ns);
  return put_in_force(std::move(next));
}

const rig::RigCalibration& CalibrationStore::rollback(const std::string& applied_by, int64_t now_ns) {
  check_applied_by(applied_by);
  if (!previous_) {
    throw CalibrationRefused("no previous calibration to roll back to (revision " +
                             std::to_string(in_force_.calibration.revision) + " is the only one kept)");
  }
  rig::RigCalibration next = *previous_;
  const std::string source =
      "rollback to revision " + std::to_string(previous_->calibration.revision) +
      (previous_->calibration.source.empty() ? "" : " (" + previous_->calibration.source + ")");
  next.calibration = next_provenance(source, applied_by, now_ns);
  return put_in_force(std::move(next));
}

rig::CalibrationProvenance CalibrationStore::next_provenance(const std::string& source, const std::string& applied_by,
                                                             int64_t now_ns) const {
  rig::CalibrationProvenance p;
  p.revision = in_force_.calibration.revision + 1;
  p.source = source;
  p.applied_by = applied_by;
  p.applied_utc = utc_seconds(now_ns);
  p.replaces_revision = in_force_.calibration.revision;
  return p;
}

const rig::RigCalibration& CalibrationStore::put_in_force(rig::RigCalibration next) {
  if (next.calibration.revision > rig::kMaxCalibrationRevision) {
    throw CalibrationRefused("the revision would exceed " + std::to_string(rig::kMaxCalibrationRevision));
  }
  try {
    next.validate("rig_yaml");
  } catch (const std::exception& e) {
    throw CalibrationRefused(e.what());
  }
  std::error_code ec;
  const std::filesystem::path dir = config_.rig_path.parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
  if (ec) throw CalibrationRefused("cannot create " + dir.string() + ": " + ec.message());
  // The rig in force goes to RIG.previous first, then the new one replaces RIG; both renames are atomic, so a
  // crash leaves either the old pair or old-as-previous with the old or the new rig in force, never half a
  // file.
  try {
    in_force_.save_file(config_.previous_path().string());
  } catch (const std::exception& e) {
    throw CalibrationRefused(std::string("the rig in force could not be kept: ") + e.what());
  }
  try {
    next.save_file(config_.rig_path.string());
  } catch (const std::exception& e) {
    // Put the previous file back as it was, so disk and memory keep agreeing.
    try {
      if (previous_) {
        previous_->save_file(config_.previous_path().string());
      } else {
        std::filesystem::remove(config_.previous_path());
      }
    } catch (const std::exception& restore) {
      spdlog::warn("calibration: {} could not be restored: {}", config_.previous_path().string(),
                   restore.what());
    }
    throw CalibrationRefused(std::string("the new rig could not be written: ") + e.what());
  }
  previous_ = std::move(in_force_);
  in_force_ = std::move(next);
  return in_force_;
}

}  // namespace thermolio::daemon
