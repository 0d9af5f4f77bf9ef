#pragma once
// A saved session's manifest, session.json: whose it is (device, site, session), when its data was taken (the
// first and last trajectory pose, UTC, and the local time of day at the site) and which file of the folder
// holds what. The daemon writes it with every `save` (and at exit with --save-out); thermolio-analyze reads it
// to know a session without opening its map.
//
//   {"format": "thermolio-session", "version": 1, "device_id": "sim-rig", "site": "default",
//    "session_id": "20261225T031200Z-sim-rig", "software_version": "...", "saved_utc": "2026-...Z",
//    "saved_ns": ..., "start_ns": ..., "end_ns": ..., "utc_offset_h": 8, "time_of_day_start_h": 12.75,
//    "time_of_day_end_h": 12.77, "poses": 341, "trajectory_segments": 1, "map_voxels": 186128,
//    "files": {"config": "config.yaml", "status": "status.json", "rig": "rig.yaml",
//              "trajectory": "trajectory.tum", "map": "map.tlmap", "cloud": "map.ply"}}
//
// A file the daemon did not save (no LIO, so no trajectory; no fusion, so no map) is absent from "files".
// A session that `thermolio-analyze merge` made from others says so: "merged_from": [{"folder": "west",
// "session_id": "..."}, ...], the first being the one whose frame (and voxel grid) the merged model is in; a
// session the daemon saved has no such key.
#include <cstddef>
#include <cstdint>
#include <map>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace thermolio::session {

// A session folder or manifest that is missing, malformed or of another format; the message names the file.
class SessionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kManifestFile = "session.json";
inline constexpr int kManifestVersion = 1;

// One of the sessions a merged session was made from: its folder's name and its session id.
struct MergedSource {
  std::string folder, session_id;
  friend bool operator==(const MergedSource&, const MergedSource&) = default;
};

struct SessionManifest {
  std::string device_id, site, session_id, software_version;
  int64_t saved_ns = 0;
  int64_t start_ns = 0, end_ns = 0;  // UTC ns of the first and last trajectory pose; 0 when there is none
  double utc_offset_h = 0.0;         // the site's offset from UTC (the daemon's session.utc_offset_h)
  std::size_t poses = 0, trajectory_segments = 0, map_voxels = 0;
  std::map<std::string, std::string> files;  // role ("map", "trajectory", "rig", ...) -> file in the folder
  std::vector<MergedSource> merged_from;     // empty unless `merge` made this session from others

  bool has_data_span() const { return start_ns != 0 && end_ns >= start_ns; }
};

// Local time of day at the site, hours in [0, 24), of a UTC time.
double local_time_of_day_h(int64_t utc_ns, double utc_offset_h);
// "12:45": a time of day in hours (local_time_of_day_h) as a clock shows it, to the nearest minute; the clock
// goes round, so 23:59:30 and later is "00:00", as is 24 h.
std::string clock_text(double time_of_day_h);

nlohmann::json to_json(const SessionManifest& manifest);
// Throws SessionError "SOURCE: why" (a missing or mistyped key, another format or version).
SessionManifest manifest_from_json(const nlohmann::json& j, const std::string& source);
// The bytes of a session.json: anything that is no manifest (not JSON, a number beyond range, ...) is a
// SessionError "SOURCE: why", never another exception.
SessionManifest parse_manifest(std::string_view text, const std::string& source);

}  // namespace thermolio::session
