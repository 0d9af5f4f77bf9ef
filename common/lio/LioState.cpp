#include "common/lio/LioState.hpp"

namespace thermolio::lio {

const char* to_string(LioStatus status) {
  switch (status) {
    case LioStatus::NotStarted: return "not_started";
    case LioStatus::Initialising: return "initialising";
    case LioStatus::Tracking: return "tracking";
    case LioStatus::Degenerate: return "degenerate";
    case LioStatus::Diverged: return "diverged";
  }
  return "unknown";
}

const char* to_string(LioMode mode) {
  switch (mode) {
    case LioMode::Undecided: return "undecided";
    case LioMode::LidarInertial: return "LiDAR-inertial";
    case LioMode::LidarOnlyConstantVelocity: return "LiDAR-only (constant velocity)";
  }
  return "unknown";
}

}  // namespace thermolio::lio
