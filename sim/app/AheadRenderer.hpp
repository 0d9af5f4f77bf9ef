#pragma once
// The live camera's frames rendered one period ahead. A GigE Vision camera stamps a frame at exposure and
// sends it after read-out; the simulated camera stamps it at the period boundary it woke for and sends it
// once the pixels are there. Rendering on request would put the whole render time (~15 ms of a 20 ms
// period) between stamp and send, a latency no receiver can tell from clock offset. Frame instants are
// regular, so while frame k goes out, frame k + 1 is rendered on this worker thread for the instant one
// period later; a request for another instant (the camera woke late and skipped a slot, or the client
// changed the rate) is rendered on demand.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

namespace thermolio::sim {

class AheadRenderer {
 public:
  using RenderFn = std::function<void(int64_t host_time_ns, std::span<std::uint16_t> pixels)>;
  // `render` is only ever called from the worker thread.
  AheadRenderer(std::size_t pixel_count, RenderFn render);
  ~AheadRenderer();
  AheadRenderer(const AheadRenderer&) = delete;
  AheadRenderer& operator=(const AheadRenderer&) = delete;

  // The frame for host_time_ns into `out` (waits for it if it is not ready), then starts rendering the next
  // one, predicted from the spacing of the last two requests (or default_period_ns at first).
  void frame(int64_t host_time_ns, int64_t default_period_ns, std::span<std::uint16_t> out);

  std::uint64_t predicted() const { return predicted_.load(); }  // frames that were ready in time
  std::uint64_t on_demand() const { return on_demand_.load(); }  // frames rendered while the camera waited

 private:
  void run();

  RenderFn render_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::uint16_t> buffer_;
  int64_t wanted_ns_ = -1;    // the instant the worker should render (or is rendering)
  int64_t rendered_ns_ = -1;  // the instant buffer_ holds
  bool busy_ = false;
  bool stop_ = false;
  int64_t last_request_ns_ = -1;
  std::atomic<std::uint64_t> predicted_{0}, on_demand_{0};
  std::thread worker_;
};

}  // namespace thermolio::sim
