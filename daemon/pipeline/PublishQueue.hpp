#pragma once
// The queue in front of a publisher's thread (daemon/lio/LioPublisher's clouds, daemon/fusion/
// FusedCloudPublisher): a BoundedQueue and the count of items pushed and not yet published, so that
// drain() knows when the thread caught up. (A stage's thread keeps the same count in StageWorker.)
//
// Thread-safety: push(), drain(), more_than_half_full(), health() and close() from any thread; serve() on
// the publisher's thread.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <thread>

#include "common/status/HealthSnapshot.hpp"
#include "daemon/pipeline/BoundedQueue.hpp"

namespace thermolio::daemon {

template <class T>
class PublishQueue {
 public:
  PublishQueue(std::string name, size_t capacity) : queue_(std::move(name), capacity) {}

  // An older item the queue dropped to make room counts as published.
  void push(T&& item) {
    ++pending_;
    if (!queue_.push(std::move(item))) --pending_;
  }

  // The publisher's thread: publishes each item as it arrives; returns once `stop` is set and nothing came
  // for 100 ms.
  template <class Publish>
  void serve(const std::atomic<bool>& stop, Publish&& publish) {
    while (true) {
      std::optional<T> item = queue_.pop(std::chrono::milliseconds(100));
      if (!item) {
        if (stop) return;
        continue;
      }
      publish(*item);
      --pending_;
    }
  }

  // Waits until every item pushed so far is done; false on timeout.
  bool drain(double timeout_s) const {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (pending_ > 0) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
  }

  bool more_than_half_full() const { return queue_.health().more_than_half_full(); }
  status::QueueStatus health() const { return queue_.health(); }
  void close() { queue_.close(); }

 private:
  BoundedQueue<T> queue_;
  std::atomic<uint64_t> pending_{0};
};

}  // namespace thermolio::daemon
