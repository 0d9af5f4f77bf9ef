#include "clients/analyze/SessionsCommand.hpp"

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/session/SessionFolder.hpp"
#include "common/util/Time.hpp"

namespace thermolio::analyze {

namespace {

struct SessionsOptions {
  std::vector<std::string> session_dirs;
  std::string site_dir;
  std::vector<std::string> require{"map", "trajectory"};
  bool json = false;
};

nlohmann::json session_json(const session::SessionFolder& s) {
  nlohmann::json j = session::to_json(s.manifest);
  j["folder"] = s.dir.string();
  j["name"] = s.name();
  j["rig_sha256"] = s.rig_sha256;
  j["duration_s"] = s.manifest.has_data_span() ? double(s.manifest.end_ns - s.manifest.start_ns) * 1e-9 : 0.0;
  return j;
}

void print_table(const std::vector<session::SessionFolder>& sessions) {
  std::printf("%-24s %-12s %-10s %-20s %-13s %8s %7s %9s  %s\n", "session", "device", "site", "start (UTC)",
              "local time", "duration", "poses", "voxels", "rig");
  for (const session::SessionFolder& s : sessions) {
    const session::SessionManifest& m = s.manifest;
    const std::string start = m.has_data_span() ? util::format_utc(m.start_ns).substr(0, 19) : "-";
    const std::string local =
        m.has_data_span()
            ? session::clock_text(session::local_time_of_day_h(m.start_ns, m.utc_offset_h)) + "-" +
                  session::clock_text(session::local_time_of_day_h(m.end_ns, m.utc_offset_h))
            : "-";
    const double duration_s = m.has_data_span() ? double(m.end_ns - m.start_ns) * 1e-9 : 0.0;
    std::printf("%-24s %-12s %-10s %-20s %-13s %7.1fs %7zu %9zu  %s\n", s.name().c_str(), m.device_id.c_str(),
                m.site.c_str(), start.c_str(), local.c_str(), duration_s, m.poses, m.map_voxels,
                s.rig_sha256.empty() ? "-" : s.rig_sha256.substr(0, 12).c_str());
  }
}

int run_sessions(const SessionsOptions& o) {
  std::vector<session::SessionFolder> sessions;
  std::vector<std::string> skipped;
  try {
    if (!o.site_dir.empty()) {
      session::Site site = session::load_site(o.site_dir);
      sessions = std::move(site.sessions);
      skipped = std::move(site.skipped);
    }
    for (const std::string& dir : o.session_dirs) sessions.push_back(session::load_session(dir));
  } catch (const session::SessionError& e) {
    std::fprintf(stderr, "thermolio-analyze sessions: %s\n", e.what());
    return kExitBadInput;
  }
  const session::Consistency c = session::check_consistency(sessions, o.require);
  if (o.json) {
    nlohmann::json j{{"sessions", nlohmann::json::array()},
                     {"skipped", skipped},
                     {"errors", c.errors},
                     {"warnings", c.warnings}};
    for (const session::SessionFolder& s : sessions) j["sessions"].push_back(session_json(s));
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    print_table(sessions);
    for (const std::string& s : skipped) std::printf("  skipped %s\n", s.c_str());
    for (const std::string& w : c.warnings) std::printf("  warning: %s\n", w.c_str());
  }
  for (const std::string& e : c.errors) std::fprintf(stderr, "thermolio-analyze sessions: %s\n", e.c_str());
  return c.errors.empty() ? kExitOk : kExitBadInput;
}

}  // namespace

Subcommand add_sessions_command(CLI::App& parent) {
  auto o = std::make_shared<SessionsOptions>();
  CLI::App* app = parent.add_subcommand(
      "sessions",
      "List saved sessions (the folders `thermolio-ctl save` and `thermolio-daemon --save-out` write): when each\n"
      "was taken (UTC, and the local time of day from session.utc_offset_h), its poses and voxels, its rig; and\n"
      "what stands in the way of analysing them together. Exit 2 when a session lacks a file --require names.");
  app->add_option("--session", o->session_dirs, "A session folder (repeatable)")->check(CLI::ExistingDirectory);
  app->add_option("--site", o->site_dir, "A site folder: every sub-folder with a session.json")
      ->check(CLI::ExistingDirectory);
  app->add_option("--require", o->require, "Files every session must hold (roles of session.json's files)")
      ->delimiter(',')
      ->check(CLI::IsMember({"map", "trajectory", "rig", "cloud", "config", "status"}))
      ->capture_default_str();
  app->add_flag("--json", o->json, "Print the sessions, skipped folders, errors and warnings as JSON");
  app->callback([o] {
    if (o->session_dirs.empty() && o->site_dir.empty()) throw CLI::RequiredError("sessions: --session or --site");
  });
  return {app, [o] { return run_sessions(*o); }};
}

}  // namespace thermolio::analyze
