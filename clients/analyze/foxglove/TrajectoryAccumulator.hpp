#pragma once
// The path of one rig for foxglove::PosesInFrame: the body poses, thinned to one per step_m of travel (a
// 50 Hz pose stream of a rig standing still would otherwise grow the path, and every message repeats it).
#include <vector>

#include "clients/analyze/foxglove/FoxgloveMessages.hpp"

namespace thermolio::analyze::foxglove {

class TrajectoryAccumulator {
 public:
  explicit TrajectoryAccumulator(double step_m) : step_m_(step_m) {}

  // Keeps `pose` when it is the first or at least step_m from the last pose kept; true when kept.
  bool add(const Pose& pose);
  const std::vector<Pose>& poses() const { return poses_; }

 private:
  double step_m_;
  std::vector<Pose> poses_;
};

}  // namespace thermolio::analyze::foxglove
