#pragma once
// Trajectories read from TUM RGB-D files (`t x y z qx qy qz qw` per line, '#' comments), as the simulator's
// ground truth and the daemon's --trajectory-out write them, through the project's one TUM reader
// (common/util/TumFormat.hpp). Stamps are kept as integer nanoseconds: a double holds a UTC epoch stamp
// (~1.7e9 s) only to ~0.2 us, too coarse to interpolate 200 Hz truth.
#include <Eigen/Geometry>
#include <cstdint>
#include <istream>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "common/util/TumFormat.hpp"

namespace thermolio::analyze {

// Bad input (missing or unreadable file, malformed line, stamps not increasing, no overlap): the message
// names the file (and line). The program exits 2 on it.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct StampedPose {
  int64_t stamp_ns = 0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();                 // body origin in the world frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();     // R_world_body, unit norm

  Eigen::Isometry3d pose() const;   // T_world_body
};

using Trajectory = std::vector<StampedPose>;

// Seconds as written in TUM files to nanoseconds, exactly (see util::parse_tum_stamp_ns).
using util::parse_tum_stamp_ns;

// Reads a whole TUM file. Throws InputError "PATH:LINE: why" for a line without eight numbers, a
// quaternion that is not of unit norm (within 1e-3; small deviations are normalised away), or a stamp not
// after the previous line's; "PATH: ..." when it cannot be opened or holds no pose.
Trajectory read_tum_trajectory(const std::string& path);
// The same from a stream; `name` is used in the messages.
Trajectory parse_tum_trajectory(std::istream& in, const std::string& name);

}  // namespace thermolio::analyze
