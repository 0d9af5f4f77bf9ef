#include "common/lio/LioPipeline.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/lio/Estimator.hpp"

namespace thermolio::lio {

void LioPipelineConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  lio.validate(where);
  if (!T_imu_lidar.matrix().allFinite()) throw std::invalid_argument("rig: T_imu_lidar is not finite");
  if (reset_after_diverged_scans < 1) {
    throw std::invalid_argument("lio pipeline: reset_after_diverged_scans " +
                                std::to_string(reset_after_diverged_scans) + " is below 1");
  }
}

bool LioPipelineScan::has_pose() const {
  return result.state.status == LioStatus::Tracking || result.state.status == LioStatus::Degenerate;
}

LioPipeline::LioPipeline(LioPipelineConfig config) : config_(std::move(config)) {
  config_.validate();
  estimator_ = std::make_unique<Estimator>(config_.lio, config_.T_imu_lidar);
}

LioPipeline::~LioPipeline() = default;

void LioPipeline::add_imu(const ImuSample& sample) {
  // LiDAR-only: the estimator ignores the IMU, so its gaps mean nothing; but under lio.motion_model auto an
  // IMU that starts late (after lio.no_imu_after_s of scans) is taken: a re-initialisation with it.
  bool lidar_only = estimator_->mode() == LioMode::LidarOnlyConstantVelocity;
  if (lidar_only && config_.lio.motion_model == MotionModel::kAuto) {
    reset("IMU samples arrived: LiDAR-inertial from now on");
    lidar_only = false;
  }
  if (!lidar_only && last_imu_ns_ && config_.reset_after_gap_s > 0) {
    const int64_t gap_ns = sample.stamp_ns - *last_imu_ns_;
    const auto limit_ns = static_cast<int64_t>(config_.reset_after_gap_s * 1e9);
    if (gap_ns > limit_ns || gap_ns < -limit_ns) {
      reset(gap_ns > 0 ? "IMU gap of " + std::to_string(double(gap_ns) * 1e-9) + " s"
                       : "host clock stepped back " + std::to_string(double(-gap_ns) * 1e-9) + " s");
    }
  }
  last_imu_ns_ = sample.stamp_ns;
  estimator_->add_imu(sample);
  ++counters_.imu_samples;
  process();
}

void LioPipeline::add_scan(Scan&& scan) {
  estimator_->add_scan(std::move(scan));
  ++scans_pending_;
  ++counters_.scans_added;
}

std::vector<LioPipelineScan> LioPipeline::poll() {
  process();
  std::vector<LioPipelineScan> out;
  out.swap(done_);
  return out;
}

void LioPipeline::process() {
  if (scans_pending_ == 0) return;
  std::vector<ScanResult> results = estimator_->process();
  scans_pending_ -= std::min<uint64_t>(scans_pending_, results.size());
  for (ScanResult& r : results) take(std::move(r));
}

void LioPipeline::take(ScanResult&& r) {
  const bool diverged = r.state.status == LioStatus::Diverged;
  const std::string detail = r.state.detail;
  LioPipelineScan& out = done_.emplace_back();
  out.result = std::move(r);
  out.world_frame = world_frame_;
  out.map_points = estimator_->map().point_count();
  ++counters_.scans_processed;
  // The estimator re-initialises by itself after a divergence (a new world frame); should it stay diverged
  // anyway, the pipeline resets it.
  if (diverged) {
    ++world_frame_;
    if (++diverged_scans_ >= config_.reset_after_diverged_scans) reset("diverged: " + detail);
  } else {
    diverged_scans_ = 0;
  }
}

void LioPipeline::reset(const std::string& why) {
  spdlog::info("lio: re-initialising ({})", why);
  estimator_->reset(why);
  scans_pending_ = 0;
  diverged_scans_ = 0;
  last_imu_ns_.reset();
  ++world_frame_;
  ++counters_.resets;
}

LioState LioPipeline::latest() const { return estimator_->latest(); }

}  // namespace thermolio::lio
