// `thermolio-calib radiometric --set / --print-config` and the options that are shorthands for keys: the
// settings the command runs with, read back from what it prints by a schema of its own.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "clients/calib/radiometric/RadiometricCommand.hpp"
#include "tests/unit/clients/calib/CommandRun.hpp"

namespace thermolio::calib_cli {
namespace {

using test::CommandRun;

CommandRun run_radiometric_command(std::vector<std::string> args) {
  return test::run_calib_command("radiometric", add_radiometric_commands, std::move(args));
}

TEST(RadiometricCommandConfig, SetAndShorthandsChangeTheSettings) {
  const CommandRun run =
      run_radiometric_command({"--band", "7.5,13", "--min-settled-frames", "8", "--set", "settle.window_s=45",
                               "--set", "band_fit.max_iterations=50", "--print-config"});
  ASSERT_EQ(run.exit_code, kExitOk) << run.err;
  RadiometricSettings s;
  radiometric_schema(&s).load_yaml(run.out, "printed configuration");
  EXPECT_DOUBLE_EQ(s.measurement.nominal_band_min_um, 7.5);
  EXPECT_DOUBLE_EQ(s.measurement.nominal_band_max_um, 13.0);
  EXPECT_EQ(s.measurement.settle.min_settled_frames, 8u);
  EXPECT_DOUBLE_EQ(s.measurement.settle.window_s, 45.0);
  EXPECT_EQ(s.band_fit.max_iterations, 50);
  EXPECT_DOUBLE_EQ(s.measurement.roi.roi_fraction_of_source, 0.85);  // the default
}

TEST(RadiometricCommandConfig, RefusedValuesNameTheKey) {
  CommandRun run = run_radiometric_command({"--roi-fraction", "0.7"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("radiometric.roi.roi_fraction_of_source"), std::string::npos) << run.err;
  run = run_radiometric_command({"--band", "14,8"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("radiometric.nominal_band_max_um"), std::string::npos) << run.err;
  run = run_radiometric_command({"--set", "settle.min_settled_frames=1"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("radiometric.settle.min_settled_frames"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace thermolio::calib_cli
