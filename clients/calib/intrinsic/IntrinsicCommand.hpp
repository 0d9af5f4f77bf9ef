#pragma once
#include <string>
#include <vector>

#include "clients/calib/Subcommand.hpp"
#include "common/calib/intrinsic/ChessboardDetector.hpp"
#include "common/calib/intrinsic/CoverageMap.hpp"
#include "common/calib/intrinsic/IntrinsicCalibrator.hpp"
#include "common/config/ConfigSchema.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib_cli {

// The algorithm's settings `intrinsic` runs with, the keys of --config / --set: intrinsic.detector.*
// (preprocessing and corner detection), intrinsic.calibration.* (the solve, bad-view rejection, refusals)
// and intrinsic.coverage.* (the report's coverage grid).
struct IntrinsicSettings {
  calib::ChessboardDetectorConfig detector = config::group(&detector, "detector");
  calib::IntrinsicCalibrationConfig calibration = config::group(&calibration, "calibration");
  calib::CoverageMapConfig coverage = config::group(&coverage, "coverage");
  // Every Config's keys and rules; throws config::KeyRefused naming `where`.<key>.
  void validate(const std::string& where = "intrinsic") const;
};

// The keys of *settings under "intrinsic." (the object must outlive the schema).
config::ConfigSchema intrinsic_schema(IntrinsicSettings* settings);

// Registers the `intrinsic` subcommand(s) on parent.
std::vector<Subcommand> add_intrinsic_commands(CLI::App& parent);

}  // namespace thermolio::calib_cli
