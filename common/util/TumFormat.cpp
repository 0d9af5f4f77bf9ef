#include "common/util/TumFormat.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

namespace thermolio::util {
namespace {

constexpr int64_t kNsPerS = 1'000'000'000;

// The shortest decimal that reads back to the same double.
void append_shortest(std::string& out, double v) {
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof(buf), v);
  out.push_back(' ');
  out.append(buf, result.ec == std::errc() ? result.ptr : buf);
}

bool all_digits(std::string_view s) { return s.find_first_not_of("0123456789") == std::string_view::npos; }

std::optional<int64_t> parse_plain_decimal(std::string_view s) {
  const bool negative = !s.empty() && s[0] == '-';
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) s.remove_prefix(1);
  const std::size_t dot = s.find('.');
  const std::string_view whole = s.substr(0, dot);
  std::string_view frac = dot == std::string_view::npos ? std::string_view{} : s.substr(dot + 1);
  if (whole.empty() && frac.empty()) return std::nullopt;
  if (!all_digits(whole) || !all_digits(frac)) return std::nullopt;
  int64_t seconds = 0;
  if (!whole.empty()) {
    const auto [end, ec] = std::from_chars(whole.data(), whole.data() + whole.size(), seconds);
    if (ec != std::errc() || end != whole.data() + whole.size()) return std::nullopt;
  }
  if (seconds > std::numeric_limits<int64_t>::max() / kNsPerS - 1) return std::nullopt;
  int64_t nanos = 0;
  for (std::size_t i = 0; i < 9; ++i) nanos = nanos * 10 + (i < frac.size() ? frac[i] - '0' : 0);
  if (frac.size() > 9 && frac[9] >= '5') ++nanos;  // round half up on the tenth decimal
  const int64_t total = seconds * kNsPerS + nanos;
  return negative ? -total : total;
}

}  // namespace

std::string format_tum_stamp(int64_t stamp_ns) {
  const bool negative = stamp_ns < 0;
  const uint64_t magnitude = negative ? 0 - static_cast<uint64_t>(stamp_ns) : static_cast<uint64_t>(stamp_ns);
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%s%llu.%09llu", negative ? "-" : "",
                static_cast<unsigned long long>(magnitude / 1000000000ULL),
                static_cast<unsigned long long>(magnitude % 1000000000ULL));
  return buf;
}

std::string format_tum_line(int64_t stamp_ns, double x_m, double y_m, double z_m, double qx, double qy, double qz,
                            double qw) {
  std::string line = format_tum_stamp(stamp_ns);
  for (double v : {x_m, y_m, z_m, qx, qy, qz, qw}) append_shortest(line, v);
  return line;
}

std::optional<int64_t> parse_tum_stamp_ns(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (auto exact = parse_plain_decimal(text)) return exact;
  // Anything else (exponents): long double has a 64-bit mantissa, so ns survive for epoch stamps.
  if (text.find_first_not_of("0123456789+-.eE") != std::string_view::npos)
    return std::nullopt;  // no hex, inf
  const std::string copy(text);
  char* end = nullptr;
  const long double seconds = std::strtold(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || !std::isfinite(seconds)) return std::nullopt;
  const long double ns = std::round(seconds * 1e9L);
  if (std::abs(ns) >= 9.2e18L) return std::nullopt;
  return static_cast<int64_t>(ns);
}

std::vector<TumLine> parse_tum(std::istream& in, const std::string& name) {
  std::vector<TumLine> poses;
  std::string line;
  std::size_t previous_line = 0;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    auto fail = [&](const std::string& why) {
      throw TumFormatError(name + ":" + std::to_string(number) + ": " + why);
    };
    std::vector<std::string_view> fields;
    const std::string_view view(line);
    for (std::size_t pos = first; pos < view.size();) {
      const std::size_t end = view.find_first_of(" \t\r,", pos);
      const std::size_t stop = end == std::string_view::npos ? view.size() : end;
      if (stop > pos) fields.push_back(view.substr(pos, stop - pos));
      pos = stop + 1;
    }
    if (fields.size() != 8) {
      fail("expected 8 numbers (t x y z qx qy qz qw), got " + std::to_string(fields.size()) + " fields");
    }
    TumLine pose;
    const auto stamp = parse_tum_stamp_ns(fields[0]);
    if (!stamp) fail("stamp '" + std::string(fields[0]) + "' is not a number of seconds");
    pose.stamp_ns = *stamp;
    double v[7];
    for (int i = 0; i < 7; ++i) {
      const std::string_view f = fields[i + 1];
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v[i]);
      if (ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v[i])) {
        fail("field " + std::to_string(i + 2) + " '" + std::string(f) + "' is not a finite number");
      }
    }
    pose.x_m = v[0];
    pose.y_m = v[1];
    pose.z_m = v[2];
    pose.qx = v[3];
    pose.qy = v[4];
    pose.qz = v[5];
    pose.qw = v[6];
    // Estimators often write float precision; only a clearly wrong quaternion is an error.
    const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
    if (!(std::abs(norm - 1.0) <= 1e-3)) fail("quaternion norm " + std::to_string(norm) + " is not 1");
    if (!poses.empty() && pose.stamp_ns <= poses.back().stamp_ns) {
      fail("stamp " + std::string(fields[0]) + " s is not after the previous pose's (line " +
           std::to_string(previous_line) + ")");
    }
    previous_line = number;
    poses.push_back(pose);
  }
  if (in.bad()) throw TumFormatError(name + ": read error");
  if (poses.empty()) throw TumFormatError(name + ": no poses (only comments or empty)");
  return poses;
}

std::vector<TumLine> read_tum_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw TumFormatError(path + ": is a folder, not a TUM file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TumFormatError(path + ": cannot open for reading");
  return parse_tum(in, path);
}

}  // namespace thermolio::util
