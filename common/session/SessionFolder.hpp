#pragma once
// A session folder on disk and a site of them. A site folder holds the sessions of one structure, one
// sub-folder each (e.g. `thermolio-ctl save name=...` into a shared output.directory); what is analysed
// together must come from one rig and hold what the analysis reads, and these checks say what does not.
#include <filesystem>
#include <string>
#include <vector>

#include "common/session/SessionManifest.hpp"

namespace thermolio::session {

struct SessionFolder {
  std::filesystem::path dir;
  SessionManifest manifest;
  std::string rig_sha256;  // of the rig file, "" when the session has none: tells two calibrations apart

  // The folder's file for `role`; throws SessionError "DIR: no ROLE (why it may be missing)" when not saved.
  std::filesystem::path file(const std::string& role) const;
  std::string name() const { return dir.filename().string(); }
};

// Reads DIR/session.json and checks that every file it names is there. Throws SessionError naming the folder:
// not a folder, no session.json (a folder saved before manifests, or not a session), malformed, a file gone.
SessionFolder load_session(const std::filesystem::path& dir);

struct Site {
  std::vector<SessionFolder> sessions;  // by start time
  std::vector<std::string> skipped;     // "NAME: why" for each sub-folder that is no session
};

// Every immediate sub-folder of DIR that holds a session.json; throws SessionError when DIR is no folder or
// holds no session at all.
Site load_site(const std::filesystem::path& dir);

// What stands in the way of analysing these sessions together, one line each. Errors: one folder given twice,
// a session without a file the analysis reads (`required_roles`, e.g. {"map", "trajectory"}). Warnings, for
// the user to weigh: different rigs (device ids), different calibrations of one rig (rig files), different
// sites.
struct Consistency {
  std::vector<std::string> errors, warnings;
};
Consistency check_consistency(const std::vector<SessionFolder>& sessions,
                              const std::vector<std::string>& required_roles);

}  // namespace thermolio::session
