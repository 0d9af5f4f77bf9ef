#pragma once
// How the analysis subcommands (align, anomalies, epochs, merge, segment, report) take their sessions: the
// same --session DIR (repeatable) and --site DIR as `sessions`, loaded and checked together. A command states
// how many sessions it needs and which of their files it reads; what is missing or inconsistent comes back
// as one error naming the folders, before any map is read.
#include <CLI/App.hpp>
#include <cstddef>
#include <string>
#include <vector>

#include "common/fusion/VoxelRecord.hpp"
#include "common/session/SessionFolder.hpp"

namespace thermolio::analyze {

struct SessionInputOptions {
  std::vector<std::string> session_dirs;  // --session, in the order given
  std::string site_dir;                   // --site: every session of the folder, by start time
};

// Adds --session and --site to `app`; at least one of them is required when the command runs.
void add_session_input_options(CLI::App* app, SessionInputOptions& options);

struct SessionInputs {
  std::vector<session::SessionFolder> sessions;  // the site's first (by start time), then --session's
  std::vector<std::string> warnings;              // different rigs, calibrations, sites; skipped folders
};

// Loads the sessions and checks them (session::check_consistency). Throws session::SessionError with every
// problem in one message: a folder that is no session, fewer than min_sessions or more than max_sessions
// (0: no limit), a session without one of required_roles (e.g. {"map", "trajectory"}).
SessionInputs load_session_inputs(const SessionInputOptions& options, std::size_t min_sessions,
                                  std::size_t max_sessions, const std::vector<std::string>& required_roles);

// The voxels of a session's saved map (map.tlmap), in the session's LIO world frame. Throws
// session::SessionError naming the file when it cannot be read.
std::vector<fusion::VoxelRecord> load_session_voxels(const session::SessionFolder& session);

}  // namespace thermolio::analyze
