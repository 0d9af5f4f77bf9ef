#pragma once
// Trajectories in the TUM RGB-D benchmark format: one pose per line,
//   timestamp tx ty tz qx qy qz qw
// eight space-separated numbers, timestamp in seconds, translation in metres, the unit quaternion of the
// rotation (Hamilton, x y z w), pose = the sensor's frame in the world frame (T_world_sensor). Lines
// starting with '#' are comments. This is what evo (`evo_ape tum ...`) and the TUM tools read. The lines are
// common/util/TumFormat's, which also reads them back (util::read_tum_file).
#include <Eigen/Geometry>
#include <cstdint>
#include <fstream>
#include <string>

#include "common/util/TumFormat.hpp"

namespace thermolio::sim {

class TumWriter {
 public:
  // Creates (truncates) the file and writes `header_comment` (each line prefixed with "# ") if not empty.
  // Throws std::runtime_error naming the path when it cannot be opened.
  explicit TumWriter(const std::string& path, const std::string& header_comment = "");
  ~TumWriter();
  TumWriter(const TumWriter&) = delete;
  TumWriter& operator=(const TumWriter&) = delete;

  // One line: the stamp as seconds with all nine decimals of the nanoseconds (exact), the translation and
  // a quaternion as the shortest decimal text that reads back as the same double. Throws on a write error
  // or a non-finite pose.
  void write(int64_t stamp_ns, const Eigen::Isometry3d& T_world_sensor);
  // Flushes and closes; throws std::runtime_error if the data did not reach the file. Also called by the
  // destructor (which swallows the error).
  void close();
  std::size_t lines_written() const { return lines_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::size_t lines_ = 0;
};

// "12.000000345" etc.: seconds with exactly nine decimals, for any int64 (negative too).
using util::format_tum_stamp;

}  // namespace thermolio::sim
