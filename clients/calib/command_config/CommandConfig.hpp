#pragma once
// --config FILE, --set KEY=VALUE and --print-default-config of a thermolio-calib subcommand: its algorithm
// Configs are bound in one config::ConfigSchema under the subcommand's name
// ("extrinsic.solver.pixel_sigma_px"), so a tunable is set from a file or the command line by the key its
// Config declares (common/config/Key.hpp), and the subcommand's dedicated options that duplicate a key are
// shorthands that set it.
#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/config/ConfigSchema.hpp"

namespace thermolio::calib_cli {

struct CommandConfig {
  std::string group;                     // the subcommand's key prefix ("extrinsic")
  std::string file;                      // --config
  std::vector<std::string> assignments;  // --set, in the order given
  bool print_default = false;            // --print-default-config
  bool print_config = false;             // --print-config
  bool print_reference = false;          // --print-config-reference

  // Adds --config, --set, --print-default-config, --print-config and --print-config-reference to `app`
  // (the subcommand), keys under `group`.
  void add_options(CLI::App& app, std::string key_group);

  // After parsing, before the command runs. --print-default-config prints the schema's YAML (the defaults:
  // nothing is loaded), --print-config-reference its keys as a Markdown table, and both return kExitOk.
  // Otherwise loads --config FILE, lets `shorthands` set keys from the dedicated options, applies every --set
  // (a key may leave out the group: "solver.pixel_sigma_px"), then runs `validate` (the Configs' rules across
  // keys) and returns nullopt, or with --print-config prints the configuration so made (YAML, loadable by
  // --config) and returns kExitOk. An unknown key or a refused value (config::ConfigError,
  // config::KeyRefused) is printed as "thermolio-calib GROUP: invalid configuration: WHAT", naming the key,
  // and returns kExitBadInput.
  std::optional<int> apply(config::ConfigSchema& schema,
                           const std::function<void(config::ConfigSchema&)>& shorthands,
                           const std::function<void()>& validate) const;
};

}  // namespace thermolio::calib_cli
