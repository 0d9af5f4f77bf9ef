#include "daemon/lio/LioStage.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <stdexcept>

#include "common/livox/scan/ImuConversion.hpp"
#include "common/util/Time.hpp"
#include "daemon/health/ProcessStats.hpp"

namespace thermolio::daemon {

void LioStageConfig::validate() const {
  lio.validate("lio");
  if (queue_capacity < 16)
    throw std::invalid_argument("lio.queue_capacity: " + std::to_string(queue_capacity) + " is below 16");
  if (!(imu_g_m_s2 > 0)) throw std::invalid_argument("lio stage: imu_g_m_s2 must be > 0");
  if (!(snapshot_period_s >= 0)) throw std::invalid_argument("lio stage: snapshot_period_s must be >= 0");
  if (!T_imu_lidar.matrix().allFinite()) throw std::invalid_argument("rig: T_imu_lidar is not finite");
}

LioStage::LioStage(LioStageConfig config, ScanCallback on_scan)
    : config_(std::move(config)),
      on_scan_(std::move(on_scan)),
      queue_("lio", config_.queue_capacity),
      worker_("lio", std::chrono::milliseconds(20)) {
  config_.validate();
  estimator_ = std::make_unique<lio::Estimator>(config_.lio, config_.T_imu_lidar);
  assembler_ = std::make_unique<lio::ScanAssembler>(config_.lio.scan);
  if (!config_.stats_file.empty()) stats_ = std::make_unique<LioStatsFile>(config_.stats_file);
  StageWorker::Hooks hooks;
  hooks.take_requests = [this] { take_reset_request(); };
  hooks.pass = [this](std::chrono::milliseconds wait, uint64_t& handled) { pass(wait, handled); };
  hooks.queues_empty = [this] { return queue_.empty(); };
  hooks.end_of_stream = [this] { end_of_stream(); };
  hooks.on_error = [this](const std::exception& e) {
    // The estimator refused something it should have handled (a bug or a pathological input): start over
    // rather than stop tracking for good.
    spdlog::error("lio: {}; re-initialising", e.what());
    try {
      reset(std::string("error: ") + e.what());
    } catch (const std::exception& e2) {
      spdlog::error("lio: reset failed: {}", e2.what());
    }
  };
  hooks.close_queues = [this] { queue_.close(); };
  worker_.start(std::move(hooks));
}

LioStage::~LioStage() { stop(); }

void LioStage::stop() {
  worker_.stop();
  if (stats_) {
    try {
      stats_->flush();
    } catch (const std::exception& e) {
      spdlog::warn("lio: {}", e.what());
    }
  }
}

void LioStage::push_lidar(int64_t packet_stamp_ns, const livox::DataPacket& packet) {
  Item item;
  item.stamp_ns = packet_stamp_ns;
  item.packet = packet;
  worker_.push(queue_, std::move(item));
}

void LioStage::push_imu(int64_t stamp_ns, const livox::ImuSample& sample) {
  Item item;
  item.is_imu = true;
  item.stamp_ns = stamp_ns;
  item.imu = sample;
  worker_.push(queue_, std::move(item));
}

void LioStage::request_reset(std::string why) {
  std::lock_guard lock(mutex_);
  reset_why_ = std::move(why);
}

bool LioStage::backlogged() const { return StageWorker::more_than_half_full(queue_.health()); }

bool LioStage::drain(double timeout_s, bool end_of_stream) { return worker_.drain(timeout_s, end_of_stream); }

LioSnapshot LioStage::latest() const {
  std::lock_guard lock(mutex_);
  return snapshot_;
}

lio::LioStatus LioStage::status() const {
  std::lock_guard lock(mutex_);
  return snapshot_.valid ? snapshot_.state.status : lio::LioStatus::NotStarted;
}

LioStageCounters LioStage::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

void LioStage::take_reset_request() {
  std::optional<std::string> why;
  {
    std::lock_guard lock(mutex_);
    why.swap(reset_why_);
  }
  if (why) reset(*why);
}

void LioStage::pass(std::chrono::milliseconds wait, uint64_t& handled) {
  // A batch: the first item waited for, then whatever is already there (bounded, so a reset request or a
  // stop is seen soon).
  const auto visit = [this](const Item& i) { i.is_imu ? handle_imu(i) : handle_lidar(i); };
  if (std::optional<Item> first = queue_.pop(wait)) {
    ++handled;
    visit(*first);
    while (handled < 512) {
      std::optional<Item> next = queue_.try_pop();
      if (!next) break;
      ++handled;
      visit(*next);
    }
  }
  process_ready();
  refresh_snapshot(false);
}

void LioStage::handle_lidar(const Item& item) {
  {
    std::lock_guard lock(mutex_);
    ++counters_.lidar_packets;
  }
  done_scans_.clear();
  assembler_->add_packet(item.stamp_ns, item.packet, done_scans_);
  for (lio::Scan& scan : done_scans_) {
    estimator_->add_scan(std::move(scan));
    ++scans_pending_;
    std::lock_guard lock(mutex_);
    ++counters_.scans_assembled;
  }
  if (!done_scans_.empty()) process_ready();
}

void LioStage::handle_imu(const Item& item) {
  if (last_imu_ns_ && config_.reset_after_gap_s > 0) {
    const int64_t gap_ns = item.stamp_ns - *last_imu_ns_;
    const auto limit_ns = static_cast<int64_t>(config_.reset_after_gap_s * 1e9);
    if (gap_ns > limit_ns || gap_ns < -limit_ns) {
      reset(gap_ns > 0 ? "IMU gap of " + std::to_string(double(gap_ns) * 1e-9) + " s"
                       : "host clock stepped back " + std::to_string(double(-gap_ns) * 1e-9) + " s");
    }
  }
  last_imu_ns_ = item.stamp_ns;
  estimator_->add_imu(lio::imu_from_livox(item.stamp_ns, item.imu, config_.imu_g_m_s2));
  {
    std::lock_guard lock(mutex_);
    ++counters_.imu_samples;
  }
  if (scans_pending_ > 0) process_ready();
}

void LioStage::process_ready() {
  if (scans_pending_ == 0) return;
  std::vector<lio::ScanResult> results = estimator_->process();
  if (results.empty()) return;
  scans_pending_ -= std::min<uint64_t>(scans_pending_, results.size());
  for (lio::ScanResult& r : results) take(std::move(r));
  refresh_snapshot(true);
}

void LioStage::take(lio::ScanResult&& r) {
  const lio::LioState& s = r.state;
  note_status(s);
  // Poses while tracking (degenerate included: the pose is still the best there is). Before initialisation
  // there is no world frame yet, and a diverged pose is not one.
  if (s.status == lio::LioStatus::Tracking || s.status == lio::LioStatus::Degenerate) {
    trajectory_.add({s.stamp_ns, s.R_world_body, s.p_world_body_m, 0});
  }
  if (stats_) {
    LioStatsRow row;
    row.stamp_ns = s.stamp_ns;
    row.processing_ms = r.processing_ms;
    row.iterations = r.iterations;
    row.residuals = r.residuals;
    row.status = lio::to_string(s.status);
    row.stationary = s.stationary;
    row.map_points = estimator_->map().point_count();
    row.rss_bytes = ProcessStats::rss_bytes();
    stats_->write(row);
  }
  {
    std::lock_guard lock(mutex_);
    ++counters_.scans_processed;
    ++snapshot_.scans_processed;
  }
  const bool diverged = s.status == lio::LioStatus::Diverged;
  const std::string detail = s.detail;
  if (on_scan_) {
    try {
      on_scan_(std::move(r));
    } catch (const std::exception& e) {
      uint64_t n;
      {
        std::lock_guard lock(mutex_);
        n = counters_.callback_errors++;
      }
      if (n == 0) spdlog::warn("lio: scan consumer: {} (further errors only counted)", e.what());
    }
  }
  // The estimator re-initialises by itself after a divergence (a new world frame: a new trajectory segment);
  // should it stay diverged anyway, the stage resets it.
  if (diverged) {
    trajectory_.start_segment();
    if (++diverged_scans_ >= 3) reset("diverged: " + detail);
  } else {
    diverged_scans_ = 0;
  }
}

void LioStage::end_of_stream() {
  while (std::optional<lio::Scan> scan = assembler_->flush()) {
    estimator_->add_scan(std::move(*scan));
    ++scans_pending_;
    std::lock_guard lock(mutex_);
    ++counters_.scans_assembled;
  }
  process_ready();
  refresh_snapshot(true);
  if (stats_) stats_->flush();
}

void LioStage::reset(const std::string& why) {
  spdlog::info("lio: re-initialising ({})", why);
  estimator_->reset(why);
  // Points already assembled belong to the old stream: a new assembler starts clean at the next packet.
  assembler_ = std::make_unique<lio::ScanAssembler>(config_.lio.scan);
  scans_pending_ = 0;
  diverged_scans_ = 0;
  last_imu_ns_.reset();
  trajectory_.start_segment();
  // The count and the Initialising state are published together: a reader that sees the new reset count
  // never sees the old state.
  refresh_snapshot(true, true);
}

void LioStage::refresh_snapshot(bool force, bool count_reset) {
  const int64_t now = util::monotonic_ns();
  if (!force && double(now - last_snapshot_mono_ns_) * 1e-9 < config_.snapshot_period_s) return;
  last_snapshot_mono_ns_ = now;
  lio::LioState state = estimator_->latest();
  note_status(state);
  std::lock_guard lock(mutex_);
  if (count_reset) {
    ++counters_.resets;
    ++snapshot_.resets;
  }
  snapshot_.state = std::move(state);
  snapshot_.valid = true;
}

void LioStage::note_status(const lio::LioState& state) {
  if (logged_status_ && *logged_status_ == state.status) return;
  const char* from = logged_status_ ? lio::to_string(*logged_status_) : "-";
  logged_status_ = state.status;
  const auto level = state.status == lio::LioStatus::Diverged || state.status == lio::LioStatus::Degenerate
                         ? spdlog::level::warn
                         : spdlog::level::info;
  spdlog::log(level, "lio: {} -> {}{}{}", from, lio::to_string(state.status),
              state.detail.empty() ? "" : ": ", state.detail);
}

}  // namespace thermolio::daemon
