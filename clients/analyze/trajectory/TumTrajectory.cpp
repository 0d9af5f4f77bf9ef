#include "clients/analyze/trajectory/TumTrajectory.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

namespace thermolio::analyze {

Eigen::Isometry3d StampedPose::pose() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = orientation.toRotationMatrix();
  T.translation() = position_m;
  return T;
}

namespace {

constexpr int64_t kNsPerS = 1'000'000'000;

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
  if (frac.size() > 9 && frac[9] >= '5') ++nanos;   // round half up on the tenth decimal
  const int64_t total = seconds * kNsPerS + nanos;
  return negative ? -total : total;
}

}  // namespace

std::optional<int64_t> parse_tum_stamp_ns(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (auto exact = parse_plain_decimal(text)) return exact;
  // Anything else (exponents): long double has a 64-bit mantissa, so ns survive for epoch stamps.
  if (text.find_first_not_of("0123456789+-.eE") != std::string_view::npos) return std::nullopt;   // no hex, inf
  const std::string copy(text);
  char* end = nullptr;
  const long double seconds = std::strtold(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || !std::isfinite(seconds)) return std::nullopt;
  const long double ns = std::round(seconds * 1e9L);
  if (std::abs(ns) >= 9.2e18L) return std::nullopt;
  return static_cast<int64_t>(ns);
}

Trajectory parse_tum_trajectory(std::istream& in, const std::string& name) {
  Trajectory poses;
  std::string line;
  std::size_t previous_line = 0;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    auto fail = [&](const std::string& why) {
      throw InputError(name + ":" + std::to_string(number) + ": " + why);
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
    StampedPose pose;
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
    pose.position_m = Eigen::Vector3d(v[0], v[1], v[2]);
    const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
    // Estimators often write float precision; only a clearly wrong quaternion is an error.
    if (std::abs(q.norm() - 1.0) > 1e-3) fail("quaternion norm " + std::to_string(q.norm()) + " is not 1");
    pose.orientation = q.normalized();
    if (!poses.empty() && pose.stamp_ns <= poses.back().stamp_ns) {
      fail("stamp " + std::string(fields[0]) + " s is not after the previous pose's (line " +
           std::to_string(previous_line) + ")");
    }
    previous_line = number;
    poses.push_back(pose);
  }
  if (in.bad()) throw InputError(name + ": read error");
  if (poses.empty()) throw InputError(name + ": no poses (only comments or empty)");
  return poses;
}

Trajectory read_tum_trajectory(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a folder, not a TUM file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open for reading");
  return parse_tum_trajectory(in, path);
}

}  // namespace thermolio::analyze
