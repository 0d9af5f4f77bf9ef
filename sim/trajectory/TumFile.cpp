#include "sim/trajectory/TumFile.hpp"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "common/util/TumFormat.hpp"

namespace thermolio::sim {

TumWriter::TumWriter(const std::string& path, const std::string& header_comment) : path_(path) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error(path + ": cannot open for writing");
  if (!header_comment.empty()) {
    std::istringstream lines(header_comment);
    for (std::string line; std::getline(lines, line);) out_ << "# " << line << "\n";
  }
}

TumWriter::~TumWriter() {
  try {
    close();
  } catch (...) {
  }
}

void TumWriter::write(int64_t stamp_ns, const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) throw std::runtime_error(path_ + ": non-finite pose");
  if (!out_.is_open()) throw std::runtime_error(path_ + ": write after close");
  Eigen::Quaterniond q(T.linear());
  q.normalize();
  const Eigen::Vector3d t = T.translation();
  out_ << util::format_tum_line(stamp_ns, t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()) << '\n';
  if (!out_) throw std::runtime_error(path_ + ": write error");
  ++lines_;
}

void TumWriter::close() {
  if (!out_.is_open()) return;
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || !out_) throw std::runtime_error(path_ + ": write error");
}

std::vector<TumPose> read_tum_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open for reading");
  std::vector<TumPose> poses;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    auto fail = [&](const std::string& why) {
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + why);
    };
    std::vector<std::string> fields;
    std::istringstream split(line);
    for (std::string f; split >> f;) fields.push_back(f);
    if (fields.size() != 8) fail("expected 8 fields, got " + std::to_string(fields.size()));
    double v[8];
    for (int i = 0; i < 8; ++i) {
      const std::string& f = fields[i];
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v[i]);
      if (ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v[i]))
        fail("'" + f + "' is not a number");
    }
    TumPose pose;
    // The stamp exactly: integer seconds and up to nine decimals parsed as integers.
    const std::string& s = fields[0];
    const bool negative = s[0] == '-';
    const std::size_t dot = s.find('.');
    const std::string whole =
        s.substr(negative ? 1 : 0, dot == std::string::npos ? std::string::npos : dot - (negative ? 1 : 0));
    std::string frac = dot == std::string::npos ? "" : s.substr(dot + 1);
    if (frac.size() > 9 || whole.find_first_not_of("0123456789") != std::string::npos ||
        frac.find_first_not_of("0123456789") != std::string::npos) {
      pose.stamp_ns = static_cast<int64_t>(std::llround(v[0] * 1e9));  // other notations: to double precision
    } else {
      frac.resize(9, '0');
      pose.stamp_ns = (whole.empty() ? 0 : std::stoll(whole)) * 1000000000LL + std::stoll(frac);
      if (negative) pose.stamp_ns = -pose.stamp_ns;
    }
    Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-6) fail("quaternion norm " + std::to_string(q.norm()) + " is not 1");
    pose.T_world_sensor.linear() = q.normalized().toRotationMatrix();
    pose.T_world_sensor.translation() = Eigen::Vector3d(v[1], v[2], v[3]);
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace thermolio::sim
