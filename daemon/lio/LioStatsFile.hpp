#pragma once
// --lio-stats-out FILE.csv: one line per processed scan, for the benchmark scripts (tests/bench/lio/*.sh
// read these column names; keep them):
//   stamp_ns,processing_ms,iterations,residuals,status,stationary,map_points,rss_bytes,min_eigenvalue
// status is lio::to_string() of the scan's LioStatus (not_started, initialising, tracking, degenerate,
// diverged), stationary 0 or 1, rss_bytes the daemon's resident memory after the scan, min_eigenvalue the
// degeneracy measure of the scan's update (IteratedUpdate.hpp: 0 .. 1, below lio.degenerate_min_eigenvalue
// the scan is degenerate; 0 when no update ran)
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace thermolio::daemon {

struct LioStatsRow {
  int64_t stamp_ns = 0;
  double processing_ms = 0;
  int iterations = 0;
  int residuals = 0;
  std::string status;
  bool stationary = false;
  uint64_t map_points = 0;
  uint64_t rss_bytes = 0;
  double min_eigenvalue = 0;
};

inline constexpr const char* kLioStatsHeader =
    "stamp_ns,processing_ms,iterations,residuals,status,stationary,map_points,rss_bytes,min_eigenvalue";

// Not thread-safe: the LIO thread owns it.
class LioStatsFile {
 public:
  // Creates (truncates) the file and writes the header. Throws std::runtime_error naming the path.
  explicit LioStatsFile(const std::filesystem::path& path);
  // Throws std::runtime_error naming the path on a write error.
  void write(const LioStatsRow& row);
  // Flushes; throws on a write error.
  void flush();
  const std::filesystem::path& path() const { return path_; }
  uint64_t rows() const { return rows_; }

 private:
  std::filesystem::path path_;
  std::ofstream out_;
  uint64_t rows_ = 0;
};

}  // namespace thermolio::daemon
