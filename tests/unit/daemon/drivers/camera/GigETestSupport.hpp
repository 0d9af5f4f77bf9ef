#pragma once
// Shared by the GigE loopback tests: a thread-safe collector of the driver's frames, and waiting with a
// bound. The tests live in this namespace, inside the driver's: its types need no using-declarations.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "daemon/drivers/SensorDriver.hpp"

namespace thermolio::drivers::camera::gige_test {

class FrameCollector {
 public:
  drivers::ThermalCallback callback() {
    return [this](drivers::ThermalFrame&& frame) {
      std::lock_guard lock(mutex_);
      frames_.push_back(std::move(frame));
      changed_.notify_all();
    };
  }
  // Waits until `count` frames have arrived (or the timeout); returns a copy of all frames so far.
  std::vector<drivers::ThermalFrame> wait_for(size_t count, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, timeout, [&] { return frames_.size() >= count; });
    return frames_;
  }
  size_t size() const {
    std::lock_guard lock(mutex_);
    return frames_.size();
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<drivers::ThermalFrame> frames_;
};

// Polls `condition` every 20 ms; true if it held within `timeout`.
inline bool eventually(const std::function<bool()>& condition, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < until) {
    if (condition()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return condition();
}

inline thermolio_msg_SensorState state_of(const drivers::SensorDriver& driver) {
  return driver.status().front().state;
}

}  // namespace thermolio::drivers::camera::gige_test
