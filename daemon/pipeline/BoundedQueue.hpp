#pragma once
// The queue between two daemon stages: bounded, and on overload it drops the OLDEST item (the newest data
// is what a live pipeline wants) and counts it, so a slow consumer never blocks a driver thread.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>

#include "common/status/HealthSnapshot.hpp"

namespace thermolio::daemon {

template <class T>
class BoundedQueue {
 public:
  BoundedQueue(std::string name, size_t capacity) : name_(std::move(name)), capacity_(capacity ? capacity : 1) {}

  // Never blocks (beyond the lock). Returns false when an older item was dropped to make room.
  bool push(T item) {
    bool dropped = false;
    {
      std::lock_guard lock(mutex_);
      if (closed_) return true;
      if (items_.size() >= capacity_) {
        items_.pop_front();
        ++dropped_;
        dropped = true;
      }
      items_.push_back(std::move(item));
    }
    ready_.notify_one();
    return !dropped;
  }

  // Waits up to `timeout` for an item; nullopt on timeout or once closed and drained.
  template <class Rep, class Period>
  std::optional<T> pop(std::chrono::duration<Rep, Period> timeout) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, timeout, [&] { return closed_ || !items_.empty(); });
    return pop_locked();
  }
  std::optional<T> try_pop() {
    std::lock_guard lock(mutex_);
    return pop_locked();
  }

  // Wakes every waiter; later pushes are ignored, queued items can still be popped.
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }
  void reopen() {
    std::lock_guard lock(mutex_);
    closed_ = false;
  }

  bool empty() const {
    std::lock_guard lock(mutex_);
    return items_.empty();
  }

  status::QueueStatus health() const {
    std::lock_guard lock(mutex_);
    return {name_, static_cast<uint32_t>(items_.size()), static_cast<uint32_t>(capacity_), dropped_};
  }

 private:
  std::optional<T> pop_locked() {
    if (items_.empty()) return std::nullopt;
    T item = std::move(items_.front());
    items_.pop_front();
    return item;
  }

  const std::string name_;
  const size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<T> items_;
  uint64_t dropped_ = 0;
  bool closed_ = false;
};

}  // namespace thermolio::daemon
