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

}  // namespace thermolio::lio
