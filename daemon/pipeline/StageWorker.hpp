#pragma once
// The thread of a daemon stage (daemon/lio/LioStage, daemon/fusion/FusionStage): it drains the stage's
// bounded queues into the stage's single-threaded algorithm, pass after pass, until stop(). The worker owns
// what the stages share: the thread, the count of queued items not yet handled (so drain() knows when the
// algorithm caught up), the end-of-stream flush a replay asks for at its end, and the exceptions a pass
// throws (handed to the stage, which logs and counts them; the thread goes on with the next data). What a
// pass takes from which queue, and in which order, is the stage's.
//
// Thread-safety: push(), drain(), stop() and backlogged() from any thread; the hooks run on the worker's
// thread only (take_requests, pass, end_of_stream, on_error, after_pass, in this order each pass).
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "common/status/HealthSnapshot.hpp"
#include "daemon/pipeline/BoundedQueue.hpp"

namespace thermolio::daemon {

class StageWorker {
 public:
  struct Hooks {
    // Optional: before each pass, the requests other threads left for the algorithm (a reset, a new
    // calibration). Runs inside the pass's exception handling.
    std::function<void()> take_requests;
    // Takes what is queued, waiting up to `wait` when nothing is, and hands it to the algorithm; counts every
    // item it took from a queue in `handled` as it goes (the count survives an exception).
    std::function<void(std::chrono::milliseconds wait, uint64_t& handled)> pass;
    // Every queue of the stage is empty (an end-of-stream flush waits for that).
    std::function<bool()> queues_empty;
    // The end of the stream: the algorithm's last partial results go out.
    std::function<void()> end_of_stream;
    // A pass threw: log (or count) it; the worker goes on.
    std::function<void(const std::exception&)> on_error;
    // Optional: after each pass (thrown or not) and before drain() can see its items handled: publish what
    // other threads read (counters, held items).
    std::function<void()> after_pass;
    // Wakes a pass waiting on a queue (stop() calls it): close the queues.
    std::function<void()> close_queues;
  };

  // idle_wait: how long a pass waits for data when none is queued (flushing: 1 ms).
  StageWorker(std::string name, std::chrono::milliseconds idle_wait);
  ~StageWorker();
  StageWorker(const StageWorker&) = delete;
  StageWorker& operator=(const StageWorker&) = delete;

  // Starts the thread (once).
  void start(Hooks hooks);

  // Queues one item for the pass; an older item the queue dropped for it counts as handled.
  template <class T>
  void push(BoundedQueue<T>& queue, T&& item) {
    ++pending_;
    if (!queue.push(std::move(item))) --pending_;  // the oldest was dropped (counted by the queue)
  }

  // Waits until every item pushed so far was handled and, with end_of_stream, the end-of-stream flush ran
  // after that. False on timeout or once stopped.
  bool drain(double timeout_s, bool end_of_stream = false);

  // Stops the thread (idempotent); whatever is still queued is left unhandled.
  void stop();
  bool stopped() const { return stop_; }

 private:
  void run();

  const std::string name_;
  const std::chrono::milliseconds idle_wait_;
  Hooks hooks_;

  std::mutex mutex_;  // guards the flush flags
  bool flush_requested_ = false;
  uint64_t flush_generation_ = 0;  // incremented when a requested end-of-stream flush was done
  std::condition_variable idle_cv_;
  // Items pushed and not yet handled (a dropped item counts as handled): 0 = the thread is idle.
  std::atomic<uint64_t> pending_{0};

  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace thermolio::daemon
