// `thermolio-calib extrinsic --config / --set / --print-default-config / --print-config`: what the command
// runs with, read back from its --print-config output by a schema of its own (an independent reader of the
// printed YAML), and what it refuses.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "clients/calib/extrinsic/ExtrinsicCommand.hpp"
#include "tests/unit/clients/calib/CommandRun.hpp"

namespace thermolio::calib_cli {
namespace {

using test::CommandRun;

CommandRun run_extrinsic_command(std::vector<std::string> args) {
  return test::run_calib_command("extrinsic", add_extrinsic_commands, std::move(args));
}

ExtrinsicSettings settings_from_yaml(const std::string& yaml) {
  ExtrinsicSettings settings;
  extrinsic_schema(&settings).load_yaml(yaml, "printed configuration");
  return settings;
}

TEST(ExtrinsicCommandConfig, SetChangesTheSettingsTheCommandRunsWith) {
  const CommandRun run = run_extrinsic_command({"--set", "extrinsic.solver.pixel_sigma_px=2.5", "--set",
                                                "thermal_edges.min_contrast_k=0.8", "--set",
                                                "solver.match_radius_px=[25, 8]", "--print-config"});
  ASSERT_EQ(run.exit_code, kExitOk) << run.err;
  const ExtrinsicSettings s = settings_from_yaml(run.out);
  EXPECT_DOUBLE_EQ(s.procedure.solver.pixel_sigma_px, 2.5);
  EXPECT_DOUBLE_EQ(s.procedure.thermal_edges.min_contrast_k, 0.8);
  EXPECT_EQ(s.procedure.solver.match_radius_px, (std::vector<double>{25, 8}));
  // Keys not set keep their defaults.
  const ExtrinsicSettings defaults;
  EXPECT_DOUBLE_EQ(s.procedure.solver.noise.range_sigma_m, defaults.procedure.solver.noise.range_sigma_m);
  EXPECT_DOUBLE_EQ(s.capture.duration_s, 15.0);
}

TEST(ExtrinsicCommandConfig, OptionsAreShorthandsForTheirKeysAndSetWins) {
  CommandRun run = run_extrinsic_command({"--unweighted", "--no-coarse-search", "--duration-s", "7.5",
                                          "--start-s", "2", "--device-id", "rig-2", "--print-config"});
  ASSERT_EQ(run.exit_code, kExitOk) << run.err;
  ExtrinsicSettings s = settings_from_yaml(run.out);
  EXPECT_FALSE(s.procedure.solver.use_noise_model);
  EXPECT_FALSE(s.procedure.solver.coarse_search);
  EXPECT_DOUBLE_EQ(s.capture.duration_s, 7.5);
  EXPECT_DOUBLE_EQ(s.capture.start_s, 2.0);
  EXPECT_EQ(s.capture.device_id, "rig-2");

  run = run_extrinsic_command({"--unweighted", "--set", "solver.use_noise_model=true", "--print-config"});
  ASSERT_EQ(run.exit_code, kExitOk) << run.err;
  EXPECT_TRUE(settings_from_yaml(run.out).procedure.solver.use_noise_model);
}

TEST(ExtrinsicCommandConfig, RefusedValuesAndUnknownKeysNameTheKey) {
  CommandRun run = run_extrinsic_command({"--set", "solver.pixel_sigma_px=-1", "--print-config"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("extrinsic.solver.pixel_sigma_px"), std::string::npos) << run.err;
  EXPECT_EQ(run.out, "");

  // [0, 50): the open end is refused too.
  run = run_extrinsic_command({"--set", "thermal_edges.clip_low_pct=50"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("extrinsic.thermal_edges.clip_low_pct"), std::string::npos) << run.err;

  // A rule across keys (validate()), after every --set.
  run = run_extrinsic_command({"--set", "solver.match_radius_px=[5, 10]"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("extrinsic.solver.match_radius_px"), std::string::npos) << run.err;

  // A shorthand's value is checked as its key's.
  run = run_extrinsic_command({"--duration-s", "0"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("extrinsic.capture.duration_s"), std::string::npos) << run.err;

  run = run_extrinsic_command({"--set", "solver.no_such_key=1"});
  EXPECT_EQ(run.exit_code, kExitBadInput);
  EXPECT_NE(run.err.find("solver.no_such_key"), std::string::npos) << run.err;
}

TEST(ExtrinsicCommandConfig, PrintedDefaultsLoadBackThroughConfig) {
  const CommandRun defaults =
      run_extrinsic_command({"--print-default-config", "--set", "solver.max_iterations=7"});
  ASSERT_EQ(defaults.exit_code, kExitOk) << defaults.err;
  // The defaults, whatever else the command line sets.
  EXPECT_EQ(settings_from_yaml(defaults.out).procedure.solver.max_iterations, 30);
  const std::filesystem::path file = std::filesystem::path(::testing::TempDir()) / "extrinsic-defaults.yaml";
  std::ofstream(file) << defaults.out;
  const CommandRun loaded = run_extrinsic_command({"--config", file.string(), "--print-config"});
  ASSERT_EQ(loaded.exit_code, kExitOk) << loaded.err;
  // Same keys and values (only the comment heading differs).
  EXPECT_EQ(loaded.out.substr(loaded.out.find('\n')), defaults.out.substr(defaults.out.find('\n')));
}

}  // namespace
}  // namespace thermolio::calib_cli
