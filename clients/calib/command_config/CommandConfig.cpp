#include "clients/calib/command_config/CommandConfig.hpp"

#include <cstdio>
#include <iostream>

#include "clients/cli/SubcommandMain.hpp"

namespace thermolio::calib_cli {

void CommandConfig::add_options(CLI::App& app, std::string key_group) {
  group = std::move(key_group);
  app.add_option(
         "--config", file,
         "YAML file of the algorithm's keys (" + group + ".*; see --print-default-config), read first")
      ->check(CLI::ExistingFile);
  app.add_option("--set", assignments,
                 "KEY=VALUE: set one algorithm key after --config and the options that are its shorthands; "
                 "repeatable; the '" +
                     group + ".' in front may be left out");
  app.add_flag("--print-default-config", print_default,
               "Print the algorithm's keys with their defaults, ranges and help as YAML and exit");
  app.add_flag(
      "--print-config-reference", print_reference,
      "Print the algorithm's keys as a Markdown table (key, type, allowed, default, meaning) and exit");
  app.add_flag("--print-config", print_config,
               "Print the algorithm's keys as this command line sets them (--config, shorthands, --set) and "
               "exit");
}

std::optional<int> CommandConfig::apply(config::ConfigSchema& schema,
                                        const std::function<void(config::ConfigSchema&)>& shorthands,
                                        const std::function<void()>& validate) const {
  if (print_reference) {
    std::cout << schema.reference_table();
    std::cout.flush();
    return cli::kExitOk;
  }
  if (print_default) {
    std::cout << "# thermolio-calib " << group << ": the algorithm's keys and their defaults\n"
              << schema.to_yaml();
    std::cout.flush();
    return cli::kExitOk;
  }
  try {
    if (!file.empty()) schema.load_file(file);
    if (shorthands) shorthands(schema);
    for (const std::string& assignment : assignments) schema.set_assignment(assignment, "--set", group);
    if (validate) validate();
  } catch (const config::ConfigError& e) {
    std::fprintf(stderr, "thermolio-calib %s: invalid configuration: %s\n", group.c_str(), e.what());
    return cli::kExitBadInput;
  } catch (const config::KeyRefused& e) {
    std::fprintf(stderr, "thermolio-calib %s: invalid configuration: %s\n", group.c_str(), e.what());
    return cli::kExitBadInput;
  }
  if (print_config) {
    std::cout << "# thermolio-calib " << group << ": the algorithm's keys as this command line sets them\n"
              << schema.to_yaml();
    std::cout.flush();
    return cli::kExitOk;
  }
  return std::nullopt;
}

}  // namespace thermolio::calib_cli
