#include "sim/trajectory/TumFile.hpp"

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

}  // namespace thermolio::sim
