#include "common/util/TumDegenerateNotes.hpp"

#include <cstdio>
#include <fstream>
#include <string_view>

#include "common/util/TumFormat.hpp"

namespace thermolio::util {
namespace {

constexpr std::string_view kStart = "# degenerate from ";
constexpr std::string_view kEnd = "# constrained again from ";
constexpr std::string_view kStartTail = " (the poses up to the next comment are the IMU's prediction along it)";

std::optional<int64_t> stamp_after(const std::string& line, std::string_view prefix, char terminator) {
  const std::size_t end = line.find(terminator, prefix.size());
  if (end == std::string::npos) return std::nullopt;
  return parse_tum_stamp_ns(std::string_view(line).substr(prefix.size(), end - prefix.size()));
}

}  // namespace

std::string format_degenerate_start(int64_t stamp_ns, const std::string& detail) {
  return std::string(kStart) + format_tum_stamp(stamp_ns) + ": " + detail + std::string(kStartTail);
}

std::string format_degenerate_end(int64_t stamp_ns, int64_t since_ns) {
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%.3f", double(stamp_ns - since_ns) * 1e-9);
  return std::string(kEnd) + format_tum_stamp(stamp_ns) + " (degenerate for " + seconds + " s)";
}

std::vector<DegenerateStretch> read_degenerate_stretches(const std::string& tum_path) {
  std::vector<DegenerateStretch> out;
  std::ifstream in(tum_path);
  int64_t last_pose_ns = 0;
  bool open = false;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.rfind(kStart, 0) == 0) {
      const auto stamp = stamp_after(line, kStart, ':');
      if (!stamp) continue;
      DegenerateStretch s;
      s.start_ns = s.end_ns = *stamp;
      std::string detail = line.substr(line.find(':', kStart.size()) + 1);
      if (!detail.empty() && detail.front() == ' ') detail.erase(0, 1);
      if (detail.size() >= kStartTail.size() &&
          detail.compare(detail.size() - kStartTail.size(), kStartTail.size(), kStartTail) == 0)
        detail.resize(detail.size() - kStartTail.size());
      s.detail = detail;
      out.push_back(s);
      open = true;
    } else if (line.rfind(kEnd, 0) == 0) {
      const auto stamp = stamp_after(line, kEnd, ' ');
      if (open && stamp) {
        out.back().end_ns = *stamp;
        out.back().ended = true;
      }
      open = false;
    } else if (!line.empty() && line.front() != '#') {
      const std::size_t space = line.find_first_of(" \t,");
      if (const auto stamp = parse_tum_stamp_ns(std::string_view(line).substr(0, space))) last_pose_ns = *stamp;
      if (open) out.back().end_ns = last_pose_ns;
    }
  }
  return out;
}

}  // namespace thermolio::util
