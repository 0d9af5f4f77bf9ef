#include "common/session/SessionManifest.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <type_traits>
#include <nlohmann/json.hpp>

#include "common/util/Time.hpp"

namespace thermolio::session {
namespace {

constexpr const char* kFormat = "thermolio-session";
constexpr double kNsPerHour = 3600.0e9;

template <typename T>
T field(const nlohmann::json& j, const char* key, const std::string& source) {
  const auto it = j.find(key);
  if (it == j.end()) throw SessionError(source + ": no \"" + key + "\"");
  // Types checked before conversion: nlohmann would cast a float to an integer (undefined when out of range)
  // and a negative number to an unsigned one.
  bool right = false;
  if constexpr (std::is_same_v<T, std::string>) {
    right = it->is_string();
  } else if constexpr (std::is_same_v<T, double>) {
    right = it->is_number();
  } else if constexpr (std::is_unsigned_v<T>) {
    right = it->is_number_unsigned();
  } else if constexpr (std::is_integral_v<T>) {
    right = it->is_number_integer();
  } else {
    right = it->is_object() && std::all_of(it->begin(), it->end(), [](const auto& v) { return v.is_string(); });
  }
  if (!right) {
    throw SessionError(source + ": \"" + key + "\" is " + std::string(it->type_name()) + ", not the type expected");
  }
  return it->get<T>();
}

}  // namespace

double local_time_of_day_h(int64_t utc_ns, double utc_offset_h) {
  // Whole days off first (exact in integers), so the hours keep their precision for any epoch.
  constexpr int64_t kNsPerDay = 86'400'000'000'000LL;
  const int64_t in_day_ns = ((utc_ns % kNsPerDay) + kNsPerDay) % kNsPerDay;
  const double h = std::fmod(static_cast<double>(in_day_ns) / kNsPerHour + utc_offset_h + 48.0, 24.0);
  return h;
}

std::string clock_text(double time_of_day_h) {
  constexpr long kMinutesPerDay = 24 * 60;
  const long minutes =
      ((std::lround(time_of_day_h * 60.0) % kMinutesPerDay) + kMinutesPerDay) % kMinutesPerDay;
  char text[8];
  std::snprintf(text, sizeof text, "%02ld:%02ld", minutes / 60, minutes % 60);
  return text;
}

nlohmann::json to_json(const SessionManifest& m) {
  nlohmann::json j{{"format", kFormat},
                   {"version", kManifestVersion},
                   {"device_id", m.device_id},
                   {"site", m.site},
                   {"session_id", m.session_id},
                   {"software_version", m.software_version},
                   {"saved_ns", m.saved_ns},
                   {"saved_utc", util::format_utc(m.saved_ns)},
                   {"start_ns", m.start_ns},
                   {"end_ns", m.end_ns},
                   {"utc_offset_h", m.utc_offset_h},
                   {"poses", m.poses},
                   {"trajectory_segments", m.trajectory_segments},
                   {"map_voxels", m.map_voxels},
                   {"files", m.files}};
  if (!m.merged_from.empty()) {
    nlohmann::json sources = nlohmann::json::array();
    for (const MergedSource& source : m.merged_from)
      sources.push_back({{"folder", source.folder}, {"session_id", source.session_id}});
    j["merged_from"] = sources;
  }
  if (m.has_data_span()) {
    // For a reader's eye and for scripts; the analysis recomputes them from the stamps and the offset.
    j["start_utc"] = util::format_utc(m.start_ns);
    j["end_utc"] = util::format_utc(m.end_ns);
    j["time_of_day_start_h"] = local_time_of_day_h(m.start_ns, m.utc_offset_h);
    j["time_of_day_end_h"] = local_time_of_day_h(m.end_ns, m.utc_offset_h);
  }
  return j;
}

SessionManifest manifest_from_json(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw SessionError(source + ": not a JSON object");
  const std::string format = field<std::string>(j, "format", source);
  if (format != kFormat) throw SessionError(source + ": format \"" + format + "\", not \"" + kFormat + "\"");
  const int64_t version = field<int64_t>(j, "version", source);
  if (version != kManifestVersion) {
    throw SessionError(source + ": version " + std::to_string(version) + "; this program reads version " +
                       std::to_string(kManifestVersion));
  }
  SessionManifest m;
  m.device_id = field<std::string>(j, "device_id", source);
  m.site = field<std::string>(j, "site", source);
  m.session_id = field<std::string>(j, "session_id", source);
  m.software_version = field<std::string>(j, "software_version", source);
  m.saved_ns = field<int64_t>(j, "saved_ns", source);
  m.start_ns = field<int64_t>(j, "start_ns", source);
  m.end_ns = field<int64_t>(j, "end_ns", source);
  m.utc_offset_h = field<double>(j, "utc_offset_h", source);
  if (!(std::fabs(m.utc_offset_h) <= 14.0)) throw SessionError(source + ": utc_offset_h beyond +-14 h");
  m.poses = field<std::size_t>(j, "poses", source);
  m.trajectory_segments = field<std::size_t>(j, "trajectory_segments", source);
  m.map_voxels = field<std::size_t>(j, "map_voxels", source);
  m.files = field<std::map<std::string, std::string>>(j, "files", source);
  if (const auto it = j.find("merged_from"); it != j.end()) {
    if (!it->is_array())
      throw SessionError(source + ": \"merged_from\" is " + std::string(it->type_name()) + ", not an array");
    for (const nlohmann::json& entry : *it) {
      const std::string where = source + ": merged_from[" + std::to_string(m.merged_from.size()) + "]";
      if (!entry.is_object()) throw SessionError(where + " is not an object");
      m.merged_from.push_back(
          {field<std::string>(entry, "folder", where), field<std::string>(entry, "session_id", where)});
    }
  }
  if (m.device_id.empty()) throw SessionError(source + ": empty device_id");
  if (m.start_ns > m.end_ns) throw SessionError(source + ": start_ns after end_ns");
  for (const auto& [role, file] : m.files) {
    // A file of the folder itself: a manifest never sends a reader elsewhere.
    if (file.empty() || file.find('/') != std::string::npos || file.find('\\') != std::string::npos ||
        file == "." || file == "..") {
      throw SessionError(source + ": files." + role + " \"" + file + "\" is not a file name of the folder");
    }
  }
  return m;
}

SessionManifest parse_manifest(std::string_view text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error for malformed text, out_of_range for a number too large for any type (1E9999999).
    throw SessionError(source + ": not JSON: " + e.what());
  }
  return manifest_from_json(j, source);
}

}  // namespace thermolio::session
