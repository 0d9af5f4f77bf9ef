#pragma once
// The rig calibration a daemon has in force, and the one before it (issue 6 §4). Every change goes through
// apply() or rollback(): the new rig is validated (RigCalibration::from_yaml: syntax, unknown keys, values)
// and checked against the running sensors (RigCompatibility), gets revision = the one in force + 1 with its
// provenance, and is written atomically to the rig file (temporary file beside it, then rename) after the
// rig it replaces was written to RIG.previous. Anything refused throws CalibrationRefused and changes
// nothing: the calibration in force stays, in memory and on disk.
//
// Not thread-safe: the daemon calls it under one lock (daemon/calib/CalibrationService).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "common/rig/RigCalibration.hpp"
#include "daemon/calib/RigCompatibility.hpp"

namespace thermolio::daemon {

class CalibrationRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct CalibrationStoreConfig {
  std::filesystem::path rig_path;  // the rig file in force, rewritten on every change
  // A rig file is a few kB (a tabulated spectral response adds a few more): anything far larger is refused
  // before it is parsed.
  std::size_t max_rig_yaml_bytes = 256 * 1024;
  std::size_t max_applied_by_chars = 128;  // who applied it, as the client says

  // Throws std::invalid_argument naming the field.
  void validate() const;
  // RIG.previous beside the rig file: the rig the last change replaced.
  std::filesystem::path previous_path() const;
};

class CalibrationStore {
 public:
  // `in_force`: the rig the daemon started with; `previous`: the rig it replaced, if known (load_previous()).
  CalibrationStore(CalibrationStoreConfig config, rig::RigCalibration in_force,
                   std::optional<rig::RigCalibration> previous = std::nullopt);

  // The previous rig kept beside `config.rig_path`, if there is a valid one; a damaged one is reported in
  // `problem` and ignored.
  static std::optional<rig::RigCalibration> load_previous(const CalibrationStoreConfig& config,
                                                          std::string* problem);

  const rig::RigCalibration& in_force() const noexcept { return in_force_; }
  const std::optional<rig::RigCalibration>& previous() const noexcept { return previous_; }
  int64_t revision() const noexcept { return in_force_.calibration.revision; }
  const CalibrationStoreConfig& config() const noexcept { return config_; }

  // Puts the rig of `rig_yaml` in force with the next revision. Throws CalibrationRefused: malformed or
  // invalid YAML (the message names the key), too large, incompatible with `running`, or a file that cannot
  // be written.
  const rig::RigCalibration& apply(const std::string& rig_yaml, const std::string& applied_by,
                                   const RunningSensors& running, int64_t now_ns);
  // Puts the previous rig back in force, as the next revision (the rig it replaces becomes the previous one,
  // so a second rollback undoes the first). Throws CalibrationRefused when there is no previous rig or the
  // file cannot be written.
  const rig::RigCalibration& rollback(const std::string& applied_by, int64_t now_ns);

 private:
  // The provenance of the next revision: the daemon states who applied it, when, and what it replaces.
  rig::CalibrationProvenance next_provenance(const std::string& source, const std::string& applied_by,
                                             int64_t now_ns) const;
  const rig::RigCalibration& put_in_force(rig::RigCalibration next);
  void check_applied_by(const std::string& applied_by) const;

  CalibrationStoreConfig config_;
  rig::RigCalibration in_force_;
  std::optional<rig::RigCalibration> previous_;
};

}  // namespace thermolio::daemon
