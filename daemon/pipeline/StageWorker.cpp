#include "daemon/pipeline/StageWorker.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

namespace thermolio::daemon {

StageWorker::StageWorker(std::string name, std::chrono::milliseconds idle_wait)
    : name_(std::move(name)), idle_wait_(idle_wait) {}

StageWorker::~StageWorker() { stop(); }

void StageWorker::start(Hooks hooks) {
  if (thread_.joinable()) throw std::logic_error(name_ + ": worker started twice");
  if (!hooks.pass || !hooks.queues_empty || !hooks.end_of_stream || !hooks.on_error || !hooks.close_queues) {
    throw std::invalid_argument(name_ +
                                ": worker hooks pass, queues_empty, end_of_stream, on_error and "
                                "close_queues are required");
  }
  hooks_ = std::move(hooks);
  thread_ = std::thread([this] { run(); });
}

void StageWorker::stop() {
  stop_ = true;
  if (hooks_.close_queues) hooks_.close_queues();
  if (thread_.joinable()) thread_.join();
}

bool StageWorker::drain(double timeout_s, bool end_of_stream) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::unique_lock lock(mutex_);
  const uint64_t generation = flush_generation_;
  if (end_of_stream) flush_requested_ = true;
  while (true) {
    if (pending_ == 0 && (!end_of_stream || flush_generation_ != generation)) return true;
    if (stop_ || std::chrono::steady_clock::now() >= deadline) return false;
    idle_cv_.wait_for(lock, std::chrono::milliseconds(5));
  }
}

void StageWorker::run() {
  while (!stop_) {
    bool flush = false;
    {
      std::lock_guard lock(mutex_);
      flush = flush_requested_;
    }
    uint64_t handled = 0;
    try {
      if (hooks_.take_requests) hooks_.take_requests();
      hooks_.pass(flush ? std::chrono::milliseconds(1) : idle_wait_, handled);
      if (flush && hooks_.queues_empty()) {
        hooks_.end_of_stream();
        std::lock_guard lock(mutex_);
        flush_requested_ = false;
        ++flush_generation_;
      }
    } catch (const std::exception& e) {
      try {
        hooks_.on_error(e);
      } catch (const std::exception& e2) {
        spdlog::error("{}: {}", name_, e2.what());
      }
    }
    if (hooks_.after_pass) hooks_.after_pass();
    {
      // Every handled item was counted when pushed, and a drop only ever uncounts another (older) item.
      std::lock_guard lock(mutex_);
      pending_ -= handled;
    }
    idle_cv_.notify_all();
  }
}

}  // namespace thermolio::daemon
