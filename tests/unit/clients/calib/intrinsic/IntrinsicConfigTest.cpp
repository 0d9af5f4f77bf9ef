// `thermolio-calib intrinsic --set / --print-config` and the options that are shorthands for keys: the
// settings the command runs with, read back from what it prints by a schema of its own.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "clients/calib/intrinsic/IntrinsicCommand.hpp"
#include "tests/unit/clients/calib/CommandRun.hpp"

namespace thermolio::calib_cli {
namespace {

using test::CommandRun;

CommandRun run_intrinsic_command(std::vector<std::string> args) {
  return test::run_calib_command("intrinsic", add_intrinsic_commands, std::move(args));
}

IntrinsicSettings intrinsic_settings_from_yaml(const std::string& yaml) {
  IntrinsicSettings settings;
  intrinsic_schema(&settings).load_yaml(yaml, "printed configuration");
  return settings;
}

TEST(IntrinsicCommandConfig, SetAndShorthandsChangeTheSettings) {
  const CommandRun run = run_intrinsic_command({"--min-views", "9", "--no-clahe", "--fix-k3", "--set",
                                                "calibration.outlier_factor=2.5", "--set",
                                                "intrinsic.coverage.cells_x=12", "--print-config"});
  ASSERT_EQ(run.exit_code, kExitOk) << run.err;
  const IntrinsicSettings s = intrinsic_settings_from_yaml(run.out);
  EXPECT_EQ(s.calibration.min_views, 9);
  EXPECT_TRUE(s.calibration.fix_k3);
  EXPECT_DOUBLE_EQ(s.detector.preprocess.clahe_clip_limit, 0.0);
  EXPECT_DOUBLE_EQ(s.calibration.outlier_factor, 2.5);
  EXPECT_EQ(s.coverage.cells_x, 12);
  EXPECT_DOUBLE_EQ(s.calibration.max_rms_px, 1.0);  // untouched: the default
}

TEST(IntrinsicCommandConfig, RefusedValuesNameTheKey) {
  CommandRun run = run_intrinsic_command({"--min-views", "2"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("intrinsic.calibration.min_views"), std::string::npos) << run.err;

  run = run_intrinsic_command({"--set", "calibration.max_rejected_fraction=1"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("intrinsic.calibration.max_rejected_fraction"), std::string::npos) << run.err;

  // Rules across keys: low percentile above the high one, no detector left.
  run = run_intrinsic_command({"--set", "detector.preprocess.low_percentile=99.9"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("intrinsic.detector.preprocess.high_percentile"), std::string::npos) << run.err;
  run = run_intrinsic_command(
      {"--set", "detector.use_sector_based=false", "--set", "detector.use_classic=false"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("intrinsic.detector.use_classic"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace thermolio::calib_cli
