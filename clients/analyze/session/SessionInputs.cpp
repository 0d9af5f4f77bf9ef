#include "clients/analyze/session/SessionInputs.hpp"

#include <CLI/CLI.hpp>
#include <exception>
#include <memory>

#include "common/fusion/ThermalMapFile.hpp"

namespace thermolio::analyze {

void add_session_input_options(CLI::App* app, SessionInputOptions& options) {
  app->add_option("--session", options.session_dirs,
                  "A saved session folder (`thermolio-ctl save`, `thermolio-daemon --save-out`); repeatable")
      ->check(CLI::ExistingDirectory);
  app->add_option("--site", options.site_dir, "A site folder: every sub-folder with a session.json")
      ->check(CLI::ExistingDirectory);
  // The command's own checks run after parsing too: in its run function (a second callback would replace this).
  app->callback([&options, name = app->get_name()] {
    if (options.session_dirs.empty() && options.site_dir.empty()) throw CLI::RequiredError(name + ": --session or --site");
  });
}

SessionInputs load_session_inputs(const SessionInputOptions& options, std::size_t min_sessions,
                                  std::size_t max_sessions, const std::vector<std::string>& required_roles) {
  SessionInputs inputs;
  if (!options.site_dir.empty()) {
    session::Site site = session::load_site(options.site_dir);
    inputs.sessions = std::move(site.sessions);
    for (const std::string& s : site.skipped) inputs.warnings.push_back("skipped " + s);
  }
  for (const std::string& dir : options.session_dirs) inputs.sessions.push_back(session::load_session(dir));

  std::string errors;
  const auto add_error = [&errors](const std::string& e) { errors += (errors.empty() ? "" : "; ") + e; };
  const std::size_t n = inputs.sessions.size();
  if (n < min_sessions)
    add_error("needs " + std::to_string(min_sessions) + " session" + (min_sessions == 1 ? "" : "s") + ", got " +
              std::to_string(n));
  if (max_sessions > 0 && n > max_sessions)
    add_error("takes at most " + std::to_string(max_sessions) + " session" + (max_sessions == 1 ? "" : "s") +
              ", got " + std::to_string(n));
  const session::Consistency c = session::check_consistency(inputs.sessions, required_roles);
  for (const std::string& e : c.errors) add_error(e);
  if (!errors.empty()) throw session::SessionError(errors);
  inputs.warnings.insert(inputs.warnings.end(), c.warnings.begin(), c.warnings.end());
  return inputs;
}

std::vector<fusion::VoxelRecord> load_session_voxels(const session::SessionFolder& session) {
  const std::string path = session.file("map").string();
  try {
    return fusion::load_map(path).all_voxels();
  } catch (const session::SessionError&) {
    throw;
  } catch (const std::exception& e) {
    throw session::SessionError(e.what());  // load_map names the file and the offset
  }
}

}  // namespace thermolio::analyze
