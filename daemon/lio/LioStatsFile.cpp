#include "daemon/lio/LioStatsFile.hpp"

#include <cstdio>
#include <stdexcept>

namespace thermolio::daemon {

LioStatsFile::LioStatsFile(const std::filesystem::path& path) : path_(path) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error(path.string() + ": cannot open the LIO statistics file for writing");
  out_ << kLioStatsHeader << '\n';
  if (!out_) throw std::runtime_error(path.string() + ": write error");
}

void LioStatsFile::write(const LioStatsRow& row) {
  char ms[32];
  std::snprintf(ms, sizeof(ms), "%.3f", row.processing_ms);
  out_ << row.stamp_ns << ',' << ms << ',' << row.iterations << ',' << row.residuals << ',' << row.status << ','
       << (row.stationary ? 1 : 0) << ',' << row.map_points << ',' << row.rss_bytes << ',';
  char eigenvalue[32];
  std::snprintf(eigenvalue, sizeof(eigenvalue), "%.3g", row.min_eigenvalue);
  out_ << eigenvalue << '\n';
  if (!out_) throw std::runtime_error(path_.string() + ": write error");
  ++rows_;
}

void LioStatsFile::flush() {
  out_.flush();
  if (!out_) throw std::runtime_error(path_.string() + ": write error");
}

}  // namespace thermolio::daemon
