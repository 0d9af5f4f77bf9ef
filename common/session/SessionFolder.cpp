#include "common/session/SessionFolder.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "common/util/Sha256.hpp"

namespace thermolio::session {
namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SessionError(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw SessionError(path.string() + ": read error");
  return std::move(text).str();
}

// Why a role may be absent, for the message.
std::string why_absent(const std::string& role) {
  if (role == "trajectory") return " (saved with lio.enabled false)";
  if (role == "map" || role == "cloud") return " (saved without the thermal fusion: fusion.enabled or lio.enabled false)";
  if (role == "rig") return " (saved before rig files were part of a session)";
  return "";
}

}  // namespace

std::filesystem::path SessionFolder::file(const std::string& role) const {
  const auto it = manifest.files.find(role);
  if (it == manifest.files.end()) throw SessionError(dir.string() + ": no " + role + why_absent(role));
  return dir / it->second;
}

SessionFolder load_session(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw SessionError(dir.string() + ": not a folder");
  const std::filesystem::path manifest_path = dir / kManifestFile;
  if (!std::filesystem::is_regular_file(manifest_path, ec)) {
    throw SessionError(dir.string() + ": no " + std::string(kManifestFile) +
                       " (not a saved session, or saved by a version before session manifests: save it again)");
  }
  SessionFolder s{dir, parse_manifest(read_file(manifest_path), manifest_path.string()), ""};
  for (const auto& [role, name] : s.manifest.files) {
    if (!std::filesystem::is_regular_file(dir / name, ec)) {
      throw SessionError(dir.string() + ": " + std::string(kManifestFile) + " names " + role + " file " + name +
                         ", which is not there");
    }
  }
  if (s.manifest.files.count("rig")) s.rig_sha256 = util::sha256_hex(read_file(s.file("rig")));
  return s;
}

Site load_site(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) throw SessionError(dir.string() + ": not a folder");
  std::vector<std::filesystem::path> folders;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.is_directory(ec)) folders.push_back(entry.path());
  }
  if (ec) throw SessionError(dir.string() + ": cannot list: " + ec.message());
  std::sort(folders.begin(), folders.end());
  Site site;
  for (const auto& folder : folders) {
    try {
      site.sessions.push_back(load_session(folder));
    } catch (const SessionError& e) {
      site.skipped.push_back(folder.filename().string() + ": " + e.what());
    }
  }
  if (site.sessions.empty()) {
    std::string why = dir.string() + ": no session in its sub-folders";
    for (const std::string& s : site.skipped) why += "; " + s;
    throw SessionError(why);
  }
  std::stable_sort(site.sessions.begin(), site.sessions.end(), [](const SessionFolder& a, const SessionFolder& b) {
    return a.manifest.start_ns < b.manifest.start_ns;
  });
  return site;
}

Consistency check_consistency(const std::vector<SessionFolder>& sessions,
                              const std::vector<std::string>& required_roles) {
  Consistency c;
  std::set<std::filesystem::path> seen;
  for (const SessionFolder& s : sessions) {
    std::error_code ec;  // a folder that cannot be resolved counts as itself
    const auto canonical = std::filesystem::weakly_canonical(s.dir, ec);
    if (!seen.insert(ec ? s.dir : canonical).second) c.errors.push_back(s.dir.string() + ": given twice");
    for (const std::string& role : required_roles) {
      if (!s.manifest.files.count(role)) {
        c.errors.push_back(s.dir.string() + ": no " + role + why_absent(role));
      }
    }
  }
  if (sessions.size() < 2) return c;
  const SessionFolder& first = sessions.front();
  for (std::size_t i = 1; i < sessions.size(); ++i) {
    const SessionFolder& s = sessions[i];
    if (s.manifest.device_id != first.manifest.device_id) {
      c.warnings.push_back("different rigs: " + first.name() + " is " + first.manifest.device_id + ", " + s.name() +
                         " is " + s.manifest.device_id);
    } else if (s.rig_sha256 != first.rig_sha256) {
      c.warnings.push_back("different calibrations of " + s.manifest.device_id + ": the rig files of " +
                         first.name() + " and " + s.name() + " differ");
    }
    if (s.manifest.site != first.manifest.site) {
      c.warnings.push_back("different sites: " + first.name() + " at " + first.manifest.site + ", " + s.name() +
                         " at " + s.manifest.site);
    }
  }
  return c;
}

}  // namespace thermolio::session
