#include "sim/app/AheadRenderer.hpp"

#include <algorithm>

namespace thermolio::sim {

AheadRenderer::AheadRenderer(std::size_t pixel_count, RenderFn render)
    : render_(std::move(render)), buffer_(pixel_count), worker_([this] { run(); }) {}

AheadRenderer::~AheadRenderer() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

void AheadRenderer::run() {
  std::unique_lock lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return stop_ || (wanted_ns_ >= 0 && wanted_ns_ != rendered_ns_); });
    if (stop_) return;
    const int64_t t = wanted_ns_;
    busy_ = true;
    lock.unlock();
    render_(t, buffer_);  // only this thread touches buffer_ while busy_
    lock.lock();
    busy_ = false;
    rendered_ns_ = t;
    changed_.notify_all();
  }
}

void AheadRenderer::frame(int64_t host_time_ns, int64_t default_period_ns, std::span<std::uint16_t> out) {
  std::unique_lock lock(mutex_);
  if (rendered_ns_ == host_time_ns) {
    ++predicted_;
  } else {
    ++on_demand_;
    // Whatever the worker is on is the wrong instant: let it finish, then render this one.
    changed_.wait(lock, [&] { return stop_ || !busy_; });
    wanted_ns_ = host_time_ns;
    changed_.notify_all();
    changed_.wait(lock, [&] { return stop_ || (rendered_ns_ == host_time_ns && !busy_); });
    if (stop_) return;
  }
  std::copy_n(buffer_.begin(), std::min(buffer_.size(), out.size()), out.begin());
  const int64_t period = last_request_ns_ >= 0 && host_time_ns > last_request_ns_ &&
                                 host_time_ns - last_request_ns_ < 1'000'000'000
                             ? host_time_ns - last_request_ns_
                             : default_period_ns;
  last_request_ns_ = host_time_ns;
  wanted_ns_ = host_time_ns + period;
  changed_.notify_all();
}

}  // namespace thermolio::sim
