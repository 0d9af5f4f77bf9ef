#include "daemon/fusion/FusionStage.hpp"

#include <spdlog/spdlog.h>

#include <optional>
#include <stdexcept>
#include <utility>

#include "common/fusion/ThermalVoxelMap.hpp"
#include "common/util/Time.hpp"

namespace thermolio::daemon {

namespace {

constexpr int64_t kNsPerS = 1'000'000'000;

fusion::TimedThermalFrame pipeline_frame(drivers::ThermalFrame&& frame) {
  fusion::TimedThermalFrame f;
  f.stamp_ns = frame.host_stamp_ns;
  f.stamp_mapped = frame.host_stamp_mapped;
  f.frame_number = frame.frame_number;
  f.width_px = frame.width;
  f.height_px = frame.height;
  f.dn = std::move(frame.pixels);
  return f;
}

}  // namespace

void FusionStageConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  pipeline.validate(where);
}

FusionStage::FusionStage(FusionStageConfig config, CloudCallback on_cloud)
    : config_(std::move(config)),
      on_cloud_(std::move(on_cloud)),
      frames_("fusion/frames", config_.frame_queue_capacity),
      scans_("fusion/scans", config_.scan_queue_capacity),
      worker_("fusion", std::chrono::milliseconds(10)) {
  config_.validate();
  pipeline_ = std::make_unique<fusion::FusionPipeline>(config_.pipeline);
  calibration_revision_ = config_.pipeline.calibration_revision;
  StageWorker::Hooks hooks;
  hooks.take_requests = [this] { take_new_calibration(); };
  hooks.pass = [this](std::chrono::milliseconds wait, uint64_t& handled) { pass(wait, handled); };
  hooks.queues_empty = [this] { return frames_.empty() && scans_.empty(); };
  hooks.end_of_stream = [this] {
    std::vector<FusedScan> out;
    {
      std::lock_guard lock(map_mutex_);
      out = pipeline_->finish(util::monotonic_ns());
    }
    hand_out(std::move(out));
  };
  // A model refused something it should have handled: log, and go on with the next data rather than stop
  // fusing for good.
  hooks.on_error = [this](const std::exception& e) {
    if (!error_logged_) spdlog::error("fusion: {} (further errors are only counted)", e.what());
    error_logged_ = true;
    ++errors_;
  };
  hooks.after_pass = [this] { publish_counters(); };
  hooks.close_queues = [this] {
    frames_.close();
    scans_.close();
  };
  worker_.start(std::move(hooks));
}

FusionStage::~FusionStage() { stop(); }

void FusionStage::stop() { worker_.stop(); }

void FusionStage::push_frame(drivers::ThermalFrame&& frame) { worker_.push(frames_, std::move(frame)); }

void FusionStage::push_scan(lio::ScanResult&& scan) { worker_.push(scans_, std::move(scan)); }

bool FusionStage::drain(double timeout_s, bool end_of_stream) {
  return worker_.drain(timeout_s, end_of_stream);
}

void FusionStage::pass(std::chrono::milliseconds wait, uint64_t& handled) {
  std::optional<lio::ScanResult> scan = scans_.try_pop();
  while (handled < 4096) {
    std::optional<drivers::ThermalFrame> frame = frames_.try_pop();
    if (!frame) break;
    ++handled;
    pipeline_->add_frame(pipeline_frame(std::move(*frame)), util::monotonic_ns());
  }
  if (scan) {
    ++handled;
    const int64_t now = util::monotonic_ns();
    last_scan_mono_ns_ = now;
    std::lock_guard lock(map_mutex_);
    pipeline_->add_scan(std::move(*scan), now);
  } else if (handled == 0) {
    if (std::optional<drivers::ThermalFrame> frame = frames_.pop(wait)) {
      ++handled;
      pipeline_->add_frame(pipeline_frame(std::move(*frame)), util::monotonic_ns());
    }
  }
  std::vector<FusedScan> out;
  {
    std::lock_guard lock(map_mutex_);
    out = pipeline_->poll(util::monotonic_ns());
  }
  hand_out(std::move(out));
}

void FusionStage::hand_out(std::vector<FusedScan>&& scans) {
  if (!on_cloud_) return;
  for (FusedScan& s : scans) {
    try {
      on_cloud_(std::move(s));
    } catch (const std::exception& e) {
      if (errors_++ == 0) spdlog::warn("fusion: cloud consumer: {} (further errors only counted)", e.what());
    }
  }
}

void FusionStage::publish_counters() {
  std::lock_guard lock(mutex_);
  static_cast<fusion::FusionPipelineCounters&>(counters_) = pipeline_->counters();
  counters_.callback_errors = errors_;
  held_count_ = pipeline_->held_frames();
}

bool FusionStage::backlogged() const {
  if (frames_.health().more_than_half_full() || scans_.health().more_than_half_full()) {
    return true;
  }
  // Frames held for scans that have not come yet: wait while scans still arrive (they will release the
  // frames); once none came for a second (LIO stopped, no LiDAR in the file) waiting would not help.
  const int64_t last_scan = last_scan_mono_ns_;
  const bool scans_flowing = last_scan > 0 && util::monotonic_ns() - last_scan < kNsPerS;
  std::lock_guard lock(mutex_);
  return scans_flowing && held_count_ * 2 > config_.pipeline.max_held_frames;
}

std::vector<status::QueueStatus> FusionStage::queue_health() const {
  status::QueueStatus f = frames_.health();
  const status::QueueStatus s = scans_.health();
  std::lock_guard lock(mutex_);
  // The frames held waiting for their scans are part of the same buffer, as seen from outside.
  f.depth += static_cast<uint32_t>(held_count_);
  f.capacity += static_cast<uint32_t>(config_.pipeline.max_held_frames);
  f.dropped += counters_.frames_dropped;
  return {f, s};
}

FusionStageCounters FusionStage::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

void FusionStage::with_map(const std::function<void(fusion::ThermalVoxelMap&)>& fn) {
  std::lock_guard lock(map_mutex_);
  fn(pipeline_->map());
}

void FusionStage::read_map(const std::function<void(const fusion::ThermalVoxelMap&)>& fn) const {
  std::lock_guard lock(map_mutex_);
  fn(std::as_const(*pipeline_).map());
}

void FusionStage::set_calibration(const FusionCalibration& c) {
  // Built here (the caller's thread): a bad calibration throws to the caller and the one in use stays.
  auto next = std::make_unique<fusion::PreparedCalibration>(fusion::prepare_calibration(config_.pipeline, c));
  std::lock_guard lock(mutex_);
  pending_calibration_ = std::move(next);
}

int64_t FusionStage::calibration_revision() const {
  std::lock_guard lock(mutex_);
  return calibration_revision_;
}

void FusionStage::take_new_calibration() {
  std::unique_ptr<fusion::PreparedCalibration> next;
  {
    std::lock_guard lock(mutex_);
    next = std::move(pending_calibration_);
  }
  if (!next) return;
  pipeline_->use_calibration(std::move(*next));
  std::lock_guard lock(mutex_);
  calibration_revision_ = pipeline_->calibration_revision();
}

}  // namespace thermolio::daemon
