#include "daemon/lio/LioStage.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <stdexcept>

#include "common/util/Time.hpp"
#include "daemon/health/ProcessStats.hpp"

namespace thermolio::daemon {

void LioStageConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  pipeline.validate(where);
  if (!(snapshot_period_s >= 0)) throw std::invalid_argument("lio stage: snapshot_period_s must be >= 0");
}

LioStage::LioStage(LioStageConfig config, ScanCallback on_scan)
    : config_(std::move(config)),
      on_scan_(std::move(on_scan)),
      queue_("lio", config_.queue_capacity),
      worker_("lio", std::chrono::milliseconds(20)) {
  config_.validate();
  pipeline_ = std::make_unique<livox::LivoxLioPipeline>(config_.pipeline);
  if (!config_.stats_file.empty()) stats_ = std::make_unique<LioStatsFile>(config_.stats_file);
  StageWorker::Hooks hooks;
  hooks.take_requests = [this] { take_reset_request(); };
  hooks.pass = [this](std::chrono::milliseconds wait, uint64_t& handled) { pass(wait, handled); };
  hooks.queues_empty = [this] { return queue_.empty(); };
  hooks.end_of_stream = [this] {
    hand_out(pipeline_->finish());
    refresh_snapshot(true);
    if (stats_) stats_->flush();
  };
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
  hooks.after_pass = [this] {
    std::lock_guard lock(mutex_);
    static_cast<livox::LivoxLioPipelineCounters&>(counters_) = pipeline_->counters();
    counters_.callback_errors = callback_errors_;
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

bool LioStage::backlogged() const { return queue_.health().more_than_half_full(); }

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

void LioStage::reset(const std::string& why) {
  pipeline_->reset(why);
  refresh_snapshot(true);
}

void LioStage::pass(std::chrono::milliseconds wait, uint64_t& handled) {
  // A batch: the first item waited for, then whatever is already there (bounded, so a reset request or a
  // stop is seen soon). Each item's results go out at once, and the shared state with them: the pose
  // publisher samples it at its own rate, so a state refreshed only once a batch would thin the poses out
  // while a replay runs faster than real time.
  const auto visit = [this](const Item& i) {
    i.is_imu ? pipeline_->add_imu(i.stamp_ns, i.imu) : pipeline_->add_packet(i.stamp_ns, i.packet);
    std::vector<lio::LioPipelineScan> scans = pipeline_->poll();
    if (scans.empty()) return;
    hand_out(std::move(scans));
    refresh_snapshot(true);
  };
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
  refresh_snapshot(false);
}

void LioStage::hand_out(std::vector<lio::LioPipelineScan>&& scans) {
  for (lio::LioPipelineScan& scan : scans) {
    const lio::LioState& s = scan.result.state;
    note_status(s);
    if (scan.has_pose()) {
      // Poses of another world frame start a new segment (one, however many re-initialisations lay between).
      if (scan.world_frame != trajectory_world_frame_) {
        trajectory_.start_segment();
        trajectory_world_frame_ = scan.world_frame;
      }
      const bool degenerate = s.status == lio::LioStatus::Degenerate;
      trajectory_.add({s.stamp_ns, s.R_world_body, s.p_world_body_m, 0, degenerate, degenerate ? s.detail : ""});
    }
    if (stats_) {
      LioStatsRow row;
      row.stamp_ns = s.stamp_ns;
      row.processing_ms = scan.result.processing_ms;
      row.iterations = scan.result.iterations;
      row.residuals = scan.result.residuals;
      row.status = lio::to_string(s.status);
      row.stationary = s.stationary;
      row.map_points = scan.map_points;
      row.rss_bytes = ProcessStats::rss_bytes();
      row.min_eigenvalue = scan.result.normalised_min_eigenvalue;
      stats_->write(row);
    }
    if (!on_scan_) continue;
    try {
      on_scan_(std::move(scan.result));
    } catch (const std::exception& e) {
      if (callback_errors_++ == 0)
        spdlog::warn("lio: scan consumer: {} (further errors only counted)", e.what());
    }
  }
}

void LioStage::refresh_snapshot(bool force) {
  const int64_t now = util::monotonic_ns();
  const lio::LioPipelineCounters& c = pipeline_->lio().counters();
  // A reset is published at once, with the state it produced: a reader that sees the new reset count never
  // sees the old state.
  {
    std::lock_guard lock(mutex_);
    force = force || c.resets != snapshot_.resets;
  }
  if (!force && double(now - last_snapshot_mono_ns_) * 1e-9 < config_.snapshot_period_s) return;
  last_snapshot_mono_ns_ = now;
  lio::LioState state = pipeline_->lio().latest();
  note_status(state);
  std::lock_guard lock(mutex_);
  snapshot_.state = std::move(state);
  snapshot_.valid = true;
  snapshot_.scans_processed = c.scans_processed;
  snapshot_.resets = c.resets;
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
