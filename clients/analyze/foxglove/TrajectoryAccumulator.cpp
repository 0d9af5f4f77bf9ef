#include "clients/analyze/foxglove/TrajectoryAccumulator.hpp"

#include <cmath>

namespace thermolio::analyze::foxglove {

bool TrajectoryAccumulator::add(const Pose& pose) {
  if (!poses_.empty()) {
    const auto& last = poses_.back().position;
    const double dx = pose.position[0] - last[0], dy = pose.position[1] - last[1],
                 dz = pose.position[2] - last[2];
    if (std::sqrt(dx * dx + dy * dy + dz * dz) < step_m_) return false;
  }
  poses_.push_back(pose);
  return true;
}

}  // namespace thermolio::analyze::foxglove
