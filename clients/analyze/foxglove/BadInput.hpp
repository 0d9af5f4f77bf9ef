#pragma once
// The input recording, or one of its messages, cannot be converted: missing, not MCAP, a message that does
// not decode. what() names the file (and the message: "run.mcap message 123: ...") and the problem.
// thermolio-analyze foxglove exits 2 on it; an output that cannot be written is any other exception.
#include <stdexcept>

namespace thermolio::analyze::foxglove {

class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace thermolio::analyze::foxglove
