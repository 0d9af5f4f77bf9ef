#include "clients/analyze/report/RunFacts.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/util/TumFormat.hpp"

namespace thermolio::analyze::report {

namespace {

// A key of the daemon's JSON, or `fallback` when it is absent or of another type (status.json of an older
// daemon lacks some).
template <typename T>
T status_value(const nlohmann::json& j, const char* key, T fallback) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return fallback;
  try {
    return it->get<T>();
  } catch (const nlohmann::json::exception&) {
    return fallback;
  }
}

}  // namespace

StatusFacts read_status_facts(const std::filesystem::path& status_json) {
  StatusFacts f;
  std::ifstream in(status_json);
  if (!in) {
    f.error = status_json.string() + ": cannot open";
    return f;
  }
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = nlohmann::json::parse(text.str(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    f.error = status_json.string() + ": not a JSON object";
    return f;
  }
  f.lio_status = status_value<std::string>(j, "lio_status", "");
  f.state = status_value<std::string>(j, "state", "");
  f.config_hash = status_value<std::string>(j, "config_hash", "");
  f.uptime_s = status_value<double>(j, "uptime_s", 0);
  f.cpu_percent = status_value<double>(j, "cpu_percent", 0);
  f.rss_bytes = status_value<uint64_t>(j, "rss_bytes", 0);
  if (const auto it = j.find("sensors"); it != j.end() && it->is_array()) {
    for (const nlohmann::json& s : *it) {
      if (!s.is_object()) continue;
      f.sensors.push_back({status_value<std::string>(s, "name", "?"), status_value<std::string>(s, "state", ""),
                           status_value<std::string>(s, "detail", ""), status_value<double>(s, "rate_hz", 0),
                           status_value<uint64_t>(s, "received", 0), status_value<uint64_t>(s, "dropped", 0),
                           status_value<uint64_t>(s, "malformed", 0), status_value<uint64_t>(s, "reconnects", 0),
                           status_value<double>(s, "sync_offset_s", 0), status_value<double>(s, "sync_drift_ppm", 0),
                           status_value<double>(s, "sync_residual_s", 0)});
    }
  }
  if (const auto it = j.find("queues"); it != j.end() && it->is_array()) {
    for (const nlohmann::json& q : *it) {
      if (!q.is_object()) continue;
      f.queues.push_back({status_value<std::string>(q, "name", "?"), status_value<uint64_t>(q, "capacity", 0),
                          status_value<uint64_t>(q, "dropped", 0)});
    }
  }
  return f;
}

TrajectoryFacts read_trajectory_facts(const std::filesystem::path& tum) {
  TrajectoryFacts f;
  std::vector<util::TumLine> lines;
  try {
    lines = util::read_tum_file(tum.string());
  } catch (const util::TumFormatError& e) {
    f.error = e.what();
    return f;
  }
  f.poses = lines.size();
  f.positions_m.reserve(lines.size());
  for (const util::TumLine& l : lines) f.positions_m.emplace_back(l.x_m, l.y_m, l.z_m);
  f.duration_s = 1e-9 * static_cast<double>(lines.back().stamp_ns - lines.front().stamp_ns);
  f.min_m = f.max_m = f.positions_m.front();
  for (std::size_t i = 1; i < f.positions_m.size(); ++i) {
    const double step = (f.positions_m[i] - f.positions_m[i - 1]).norm();
    f.path_length_m += step;
    f.largest_step_m = std::max(f.largest_step_m, step);
    f.min_m = f.min_m.cwiseMin(f.positions_m[i]);
    f.max_m = f.max_m.cwiseMax(f.positions_m[i]);
  }
  f.start_to_end_m = (f.positions_m.back() - f.positions_m.front()).norm();
  f.first_stamp_ns = lines.front().stamp_ns;
  f.degenerate = util::read_degenerate_stretches(tum.string());
  return f;
}

}  // namespace thermolio::analyze::report
