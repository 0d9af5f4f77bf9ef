#include "clients/cli/SubcommandMain.hpp"

#include <cstdio>
#include <exception>

namespace thermolio::cli {

int run_subcommands(CLI::App& app, const std::vector<Subcommand>& commands, std::string_view program,
                    int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kExitOk : kExitBadInput;
  }
  try {
    for (const Subcommand& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%.*s: %s\n", static_cast<int>(program.size()), program.data(), e.what());
    return kExitOutputError;
  }
  return kExitBadInput;
}

}  // namespace thermolio::cli
