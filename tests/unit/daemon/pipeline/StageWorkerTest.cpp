// StageWorker around a toy single-threaded algorithm (a sum of the integers queued): what drain() promises
// (every item pushed before it was handled; with end_of_stream the flush ran after them), that an item the
// queue dropped on overload does not keep drain() waiting, that a pass that throws is reported and the worker
// goes on, that requests are taken between passes while idle, and that stop() ends it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "daemon/pipeline/BoundedQueue.hpp"
#include "daemon/pipeline/StageWorker.hpp"

namespace thermolio::daemon {
namespace {

// The algorithm: worker thread only, except what the test reads after drain() (which orders it).
struct Summer {
  BoundedQueue<int> queue{"toy", 8};
  StageWorker worker{"toy", std::chrono::milliseconds(10)};
  std::vector<int> seen;
  int flushes = 0;
  int errors = 0;
  std::atomic<int> requests_taken{0};
  std::atomic<bool> request{false};
  std::atomic<bool> hold{false};  // the pass waits (a slow algorithm) while set

  // held: the first pass waits until the test clears `hold` (the items pushed meanwhile stay queued).
  explicit Summer(bool start = true, bool held = false) {
    hold = held;
    if (start) this->start();
  }

  ~Summer() { worker.stop(); }  // before the members the pass uses go

  void start() {
    StageWorker::Hooks hooks;
    hooks.take_requests = [this] {
      if (request.exchange(false)) ++requests_taken;
    };
    hooks.pass = [this](std::chrono::milliseconds wait, uint64_t& handled) {
      while (hold) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      std::optional<int> item = queue.pop(wait);
      while (item) {
        ++handled;
        if (*item < 0) throw std::runtime_error("negative item " + std::to_string(*item));
        seen.push_back(*item);
        item = queue.try_pop();
      }
    };
    hooks.queues_empty = [this] { return queue.empty(); };
    hooks.end_of_stream = [this] { ++flushes; };
    hooks.on_error = [this](const std::exception&) { ++errors; };
    hooks.close_queues = [this] { queue.close(); };
    worker.start(std::move(hooks));
  }
};

TEST(StageWorker, DrainWaitsUntilEveryPushedItemWasHandled) {
  Summer s(true, true);
  for (int i = 1; i <= 5; ++i) s.worker.push(s.queue, int(i));
  EXPECT_FALSE(s.worker.drain(0.05)) << "nothing handled yet";
  s.hold = false;
  ASSERT_TRUE(s.worker.drain(10.0));
  EXPECT_EQ(s.seen, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(s.flushes, 0) << "no end-of-stream flush without asking for one";
}

TEST(StageWorker, AnEndOfStreamDrainRunsTheFlushAfterTheQueuedItems) {
  Summer s;
  for (int i = 1; i <= 3; ++i) s.worker.push(s.queue, int(i));
  ASSERT_TRUE(s.worker.drain(10.0, true));
  EXPECT_EQ(s.seen.size(), 3u);
  EXPECT_EQ(s.flushes, 1);
  ASSERT_TRUE(s.worker.drain(10.0, true));  // a second request: a second flush
  EXPECT_EQ(s.flushes, 2);
}

TEST(StageWorker, ItemsDroppedOnOverloadDoNotKeepDrainWaiting) {
  Summer s(true, true);
  for (int i = 1; i <= 20; ++i) s.worker.push(s.queue, int(i));  // capacity 8: the 12 oldest are dropped
  EXPECT_EQ(s.queue.health().dropped, 12u);
  EXPECT_TRUE(s.queue.health().more_than_half_full());
  s.hold = false;
  ASSERT_TRUE(s.worker.drain(10.0));
  EXPECT_EQ(s.seen, (std::vector<int>{13, 14, 15, 16, 17, 18, 19, 20}));
  EXPECT_FALSE(s.queue.health().more_than_half_full());
}

TEST(StageWorker, APassThatThrowsIsReportedAndTheWorkerGoesOn) {
  Summer s(true, true);
  s.worker.push(s.queue, 1);
  s.worker.push(s.queue, -2);
  s.worker.push(s.queue, 3);
  s.hold = false;
  ASSERT_TRUE(s.worker.drain(10.0)) << "the item that threw counts as handled";
  EXPECT_EQ(s.errors, 1);
  EXPECT_EQ(s.seen, (std::vector<int>{1, 3}));
  s.worker.push(s.queue, 4);
  ASSERT_TRUE(s.worker.drain(10.0, true));
  EXPECT_EQ(s.seen.back(), 4);
  EXPECT_EQ(s.flushes, 1);
}

TEST(StageWorker, RequestsAreTakenBetweenPassesWhileIdle) {
  Summer s;
  s.request = true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (s.requests_taken == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(s.requests_taken, 1) << "no item was queued: the idle pass still takes the request";
}

TEST(StageWorker, StopEndsTheThreadAndDrainThenFails) {
  Summer s;
  s.worker.push(s.queue, 1);
  ASSERT_TRUE(s.worker.drain(10.0));
  s.worker.stop();
  s.worker.stop();  // idempotent
  EXPECT_TRUE(s.worker.stopped());
  s.worker.push(s.queue, 2);  // the queue is closed: ignored
  EXPECT_FALSE(s.worker.drain(1.0));
  EXPECT_EQ(s.seen, (std::vector<int>{1}));
}

TEST(StageWorker, RefusesToStartWithoutItsHooks) {
  StageWorker worker("toy", std::chrono::milliseconds(10));
  EXPECT_THROW(worker.start({}), std::invalid_argument);
  Summer s(false);
  s.start();
  EXPECT_THROW(s.start(), std::logic_error);
}

}  // namespace
}  // namespace thermolio::daemon
