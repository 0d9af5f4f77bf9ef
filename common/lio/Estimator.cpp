#include "common/lio/Estimator.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/lio/ConstantVelocity.hpp"
#include "common/lio/Deskew.hpp"
#include "common/lio/Downsample.hpp"

namespace thermolio::lio {
namespace {

constexpr int64_t kCoastAfterNs = 2'000'000'000;

StaticInitialiserConfig initialiser_config(const LioConfig& c) {
  return {c.init_duration_s,        c.init_max_gyro_std_rad_s,    c.init_max_acc_std_m_s2,
          c.init_gravity_min_m_s2,  c.init_gravity_max_m_s2,      c.init_max_gyro_change_rad_s,
          c.init_max_acc_change_m_s2};
}

StationaryDetectorConfig stationary_config(const LioConfig& c) {
  return {c.stationary_window_s, c.stationary_max_gyro_std_rad_s, c.stationary_max_acc_std_m_s2,
          c.stationary_max_speed_m_s, c.stationary_max_rate_rad_s, c.stationary_exit_factor};
}

const LioConfig& validated(const LioConfig& c) {
  c.validate("lio");
  return c;
}

}  // namespace

Estimator::Estimator(LioConfig config, const Eigen::Isometry3d& T_imu_lidar)
    : config_(validated(config)),
      noise_{config_.gyro_noise_density_rad_s_sqrt_hz, config_.acc_noise_density_m_s2_sqrt_hz,
             config_.gyro_bias_walk_rad_s2_sqrt_hz, config_.acc_bias_walk_m_s3_sqrt_hz},
      cv_noise_(constant_velocity_noise(config_)),
      initialiser_(initialiser_config(config_)),
      stationary_(stationary_config(config_)),
      update_(config_),
      map_(config_.map),
      T_imu_lidar_(T_imu_lidar) {
  const Eigen::Matrix3d R = T_imu_lidar.linear();
  if (!T_imu_lidar.matrix().allFinite() || (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6 ||
      R.determinant() < 0) {
    throw std::invalid_argument("Estimator: T_imu_lidar is not a rigid transform");
  }
  x_.R_il = R;
  x_.t_il = T_imu_lidar.translation();
  if (config_.motion_model == MotionModel::kImu) mode_ = LioMode::LidarInertial;
  if (config_.motion_model == MotionModel::kConstantVelocity) {
    mode_ = LioMode::LidarOnlyConstantVelocity;
    detail_ = with_mode("waiting for the first scan");
  }
  if (config_.motion_model == MotionModel::kAuto) {
    char text[120];
    std::snprintf(text, sizeof text, "waiting for IMU (LiDAR-only after %.1f s of scans without one)",
                  config_.no_imu_after_s);
    detail_ = text;
  }
}

std::string Estimator::with_mode(const std::string& detail) const {
  if (!lidar_only()) return detail;
  const std::string mode = to_string(mode_);
  return detail.empty() ? mode : mode + "; " + detail;
}

void Estimator::decide_mode() {
  if (mode_ != LioMode::Undecided || scans_.empty()) return;
  const int64_t waited_ns = scans_.back().end_ns - scans_.front().start_ns;
  if (double(waited_ns) * 1e-9 < config_.no_imu_after_s) return;
  mode_ = LioMode::LidarOnlyConstantVelocity;
  char text[120];
  std::snprintf(text, sizeof text, "no IMU sample within %.1f s of scans", config_.no_imu_after_s);
  detail_ = with_mode(text);
}

void Estimator::start_lidar_only(int64_t stamp_ns) {
  constant_velocity_start(config_, x_, P_);
  gravity_norm_m_s2_ = 0;
  state_ns_ = stamp_ns;
  initialised_ = true;
  map_empty_ = true;
  poor_scans_ = 0;
  stationary_.reset();
  status_ = LioStatus::Tracking;
  detail_ = with_mode("the first scan seeds the map");
  reset_reason_.clear();
}

void Estimator::add_imu(const ImuSample& sample) {
  if (lidar_only()) {
    ++stats_.imu_ignored;
    return;
  }
  mode_ = LioMode::LidarInertial;
  const int64_t previous = imu_.newest_ns();
  if (!imu_.add(sample)) {
    ++stats_.imu_dropped;
    return;
  }
  ++stats_.imu_samples;
  if (previous != INT64_MIN && double(sample.stamp_ns - previous) * 1e-9 > config_.imu_max_gap_s) ++stats_.imu_gaps;
  stationary_.add_imu(sample);
  if (!initialised_) {
    feed_initialiser(sample);
    // Only the static window is needed before tracking starts.
    imu_.discard_before(sample.stamp_ns - int64_t(2e9 * config_.init_duration_s));
  } else if (scans_.empty() && sample.stamp_ns - state_ns_ > kCoastAfterNs) {
    // No LiDAR for a while: the state coasts on the IMU so that the buffer stays bounded (a LiDAR outage
    // of any length costs no memory); the divergence checks judge the result once scans return.
    const int64_t to = sample.stamp_ns - kCoastAfterNs / 2;
    propagate_through(x_, P_, state_ns_, to, imu_, noise_, nullptr);
    state_ns_ = to;
    imu_.discard_before(state_ns_);
  }
}

void Estimator::feed_initialiser(const ImuSample& s) {
  if (status_ == LioStatus::NotStarted) status_ = LioStatus::Initialising;
  if (const auto init = initialiser_.add(s)) {
    start_tracking(*init);
  } else {
    detail_ = reset_reason_.empty() ? initialiser_.detail() : reset_reason_ + "; " + initialiser_.detail();
  }
}

void Estimator::start_tracking(const StaticInitialisation& init) {
  const Eigen::Matrix3d R_il = x_.R_il;
  const Eigen::Vector3d t_il = x_.t_il;
  x_ = NavState{};
  x_.R = init.R_world_body;
  x_.bg = init.gyro_bias_rad_s;
  x_.g = init.gravity_world_m_s2;
  x_.R_il = R_il;
  x_.t_il = t_il;
  gravity_norm_m_s2_ = init.gravity_world_m_s2.norm();
  const auto sq = [](double v) { return v * v; };
  P_.setZero();
  P_.diagonal().segment<3>(err::kRot).setConstant(sq(config_.init_rotation_sigma_rad));
  P_.diagonal().segment<3>(err::kPos).setConstant(1e-6);  // the world's origin is the body at init
  P_.diagonal().segment<3>(err::kVel).setConstant(sq(config_.init_velocity_sigma_m_s));
  P_.diagonal().segment<3>(err::kBg).setConstant(sq(config_.init_gyro_bias_sigma_rad_s));
  P_.diagonal().segment<3>(err::kBa).setConstant(sq(config_.init_acc_bias_sigma_m_s2));
  P_.diagonal().segment<3>(err::kGrav).setConstant(sq(config_.init_gravity_sigma_m_s2));
  if (config_.estimate_extrinsic) {
    P_.diagonal().segment<3>(err::kExtRot).setConstant(sq(config_.extrinsic_rotation_sigma_rad));
    P_.diagonal().segment<3>(err::kExtPos).setConstant(sq(config_.extrinsic_translation_sigma_m));
  }
  state_ns_ = init.stamp_ns;
  initialised_ = true;
  map_empty_ = true;
  poor_scans_ = 0;
  status_ = LioStatus::Tracking;
  detail_ = "initialised; waiting for the first scan to seed the map";
  reset_reason_.clear();
}

void Estimator::add_scan(Scan scan) { scans_.push_back(std::move(scan)); }

ScanResult Estimator::untracked_result(const Scan& scan) const {
  ScanResult r;
  r.state.stamp_ns = scan.end_ns;
  // Not tracked: before the end of initialisation (or waiting for IMU), whatever the status is now.
  r.state.status = LioStatus::Initialising;
  r.state.detail = initialised_ ? with_mode("scan ends before initialisation completed") : detail_;
  r.state.mode = mode_;
  r.state.T_imu_lidar = T_imu_lidar_;
  return r;
}

std::vector<ScanResult> Estimator::process() {
  std::vector<ScanResult> results;
  decide_mode();
  if (mode_ == LioMode::Undecided && !scans_.empty()) status_ = LioStatus::Initialising;
  while (!scans_.empty() && lidar_only()) {
    const Scan& scan = scans_.front();
    if (!initialised_) start_lidar_only(scan.start_ns);
    if (scan.end_ns <= state_ns_) {
      ++stats_.scans_skipped;
      results.push_back(untracked_result(scan));
    } else {
      results.push_back(process_scan(scan));
    }
    scans_.pop_front();
  }
  while (!scans_.empty()) {
    const Scan& scan = scans_.front();
    const bool covered = !imu_.empty() && imu_.newest_ns() >= scan.end_ns;
    if (!covered) {
      if (int(scans_.size()) <= config_.max_queued_scans) break;
      ++stats_.scans_dropped;
      if (imu_.empty()) {
        status_ = LioStatus::Initialising;
        detail_ = "waiting for IMU: no IMU sample received (" + std::to_string(stats_.scans_dropped) +
                  " scans dropped)";
      }
      results.push_back(untracked_result(scan));
      scans_.pop_front();
      continue;
    }
    if (!initialised_ || scan.end_ns <= state_ns_) {
      ++stats_.scans_skipped;
      results.push_back(untracked_result(scan));
      scans_.pop_front();
      continue;
    }
    results.push_back(process_scan(scan));
    scans_.pop_front();
  }
  return results;
}

std::string Estimator::divergence(const UpdateReport& report) {
  char text[160];
  if (!x_.all_finite() || !P_.allFinite()) return "state is not finite";
  if (x_.v.norm() > config_.diverge_max_speed_m_s) {
    std::snprintf(text, sizeof text, "speed %.1f m/s above %.1f", x_.v.norm(), config_.diverge_max_speed_m_s);
    return text;
  }
  // LiDAR-only: b_g and b_a are the angular rate and the (pinned) acceleration, not biases.
  if (!lidar_only() && x_.bg.cwiseAbs().maxCoeff() > config_.diverge_max_gyro_bias_rad_s) {
    std::snprintf(text, sizeof text, "gyro bias %.3f rad/s above %.3f", x_.bg.cwiseAbs().maxCoeff(),
                  config_.diverge_max_gyro_bias_rad_s);
    return text;
  }
  if (!lidar_only() && x_.ba.cwiseAbs().maxCoeff() > config_.diverge_max_acc_bias_m_s2) {
    std::snprintf(text, sizeof text, "accelerometer bias %.2f m/s^2 above %.2f", x_.ba.cwiseAbs().maxCoeff(),
                  config_.diverge_max_acc_bias_m_s2);
    return text;
  }
  poor_scans_ = report.residuals < config_.diverge_min_residuals ? poor_scans_ + 1 : 0;
  if (poor_scans_ >= config_.diverge_max_poor_scans) {
    std::snprintf(text, sizeof text, "%d scans in a row with fewer than %d valid residuals", poor_scans_,
                  config_.diverge_min_residuals);
    return text;
  }
  return {};
}

void Estimator::deskew_and_downsample(const Scan& scan) {
  deskew_to_end(scan.points, track_, x_.R_il, x_.t_il, deskewed_);
  deskewed_points_.resize(scan.points.size());
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    deskewed_points_[i] = scan.points[i];
    deskewed_points_[i].position_m = deskewed_[i];
  }
  voxel_downsample(deskewed_points_, float(config_.downsample_leaf_m), downsampled_);
  downsampled_xyz_.resize(downsampled_.size());
  for (std::size_t i = 0; i < downsampled_.size(); ++i) downsampled_xyz_[i] = downsampled_[i].position_m;
}

ScanResult Estimator::process_scan(const Scan& scan) {
  const auto t0 = std::chrono::steady_clock::now();
  ScanResult result;
  track_.clear();
  if (lidar_only()) {
    propagate_constant_velocity(x_, P_, state_ns_, scan.end_ns, config_.cv_step_s, cv_noise_, &track_);
  } else {
    propagate_through(x_, P_, state_ns_, scan.end_ns, imu_, noise_, &track_);
  }
  state_ns_ = scan.end_ns;
  ++stats_.scans_processed;

  const int64_t track_start_ns = track_.front().stamp_ns;
  deskew_and_downsample(scan);
  result.downsampled_points = int(downsampled_.size());

  // The end pose of the track the points were deskewed with.
  Eigen::Matrix3d R_prior = x_.R;
  Eigen::Vector3d p_prior = x_.p;
  UpdateReport report;
  std::string diverged;
  if (map_empty_) {
    result.map_seeded = true;
    status_ = LioStatus::Tracking;
    detail_ = "";
  } else if (int(downsampled_.size()) >= config_.min_points_per_scan) {
    const NavState x_predicted = x_;
    const ErrorCovariance P_predicted = P_;
    report = update_.update(x_, P_, downsampled_xyz_, map_);
    // LiDAR-only: deskew again with the updated twist, update again from the same prediction.
    for (int pass = 1; lidar_only() && report.updated && pass < config_.cv_deskew_passes; ++pass) {
      constant_velocity_track_ending_at(x_, track_start_ns, scan.end_ns, config_.cv_step_s, track_);
      R_prior = x_.R;
      p_prior = x_.p;
      deskew_and_downsample(scan);
      x_ = x_predicted;
      P_ = P_predicted;
      report = update_.update(x_, P_, downsampled_xyz_, map_);
    }
    if (lidar_only()) {
      // The pinned blocks (ConstantVelocity.hpp) stay what the model says: no acceleration, no gravity.
      x_.ba.setZero();
      x_.g.setZero();
    } else {
      x_.g *= gravity_norm_m_s2_ / x_.g.norm();  // the magnitude is known from the static period
    }
    status_ = report.degenerate ? LioStatus::Degenerate : LioStatus::Tracking;
    detail_ = report.degenerate ? "degenerate geometry, weak: " + report.weak_directions : "";
    if (!report.updated) {
      detail_ = lidar_only() ? "no valid residuals: prediction only" : "no valid residuals: IMU only";
    }
  } else {
    detail_ = "scan with " + std::to_string(downsampled_.size()) + " points: " +
              (lidar_only() ? "prediction only" : "IMU only");
  }
  detail_ = with_mode(detail_);
  if (!map_empty_) diverged = divergence(report);
  result.iterations = report.iterations;
  result.residuals = report.residuals;
  result.min_information_eigenvalue = report.min_information_eigenvalue;
  result.normalised_min_eigenvalue = report.normalised_min_eigenvalue;

  if (diverged.empty()) {
    const Eigen::Matrix3f R_wl = (x_.R * x_.R_il).cast<float>();
    const Eigen::Vector3f t_wl = (x_.R * x_.t_il + x_.p).cast<float>();
    voxel_downsample(deskewed_points_, float(config_.map_insert_leaf_m), map_points_);
    world_.resize(map_points_.size());
    for (std::size_t i = 0; i < map_points_.size(); ++i) world_[i] = R_wl * map_points_[i].position_m + t_wl;
    map_.insert(world_);
    map_.recentre(x_.p);
    map_empty_ = map_.point_count() == 0;
    result.world_points_m.resize(deskewed_.size());
    result.intensity.resize(deskewed_.size());
    result.point_time_s.resize(deskewed_.size());
    for (std::size_t i = 0; i < deskewed_.size(); ++i) {
      result.world_points_m[i] = R_wl * deskewed_[i] + t_wl;
      result.intensity[i] = scan.points[i].intensity;
      result.point_time_s[i] = float(double(scan.points[i].stamp_ns - scan.end_ns) * 1e-9);
    }
    // The update moved the end pose; the propagated track moves with it rigidly (T_post T_prior^-1 T_i).
    const Eigen::Matrix3d dR = x_.R * R_prior.transpose();
    const Eigen::Vector3d dp = x_.p - dR * p_prior;
    result.body_track.reserve(track_.size());
    for (const ImuPose& pose : track_) {
      lio::TimedBodyPose b;
      b.stamp_ns = pose.stamp_ns;
      b.q_world_body = Eigen::Quaterniond(dR * pose.R).normalized();
      b.p_world_body_m = dR * pose.p + dp;
      b.omega_body_rad_s = pose.omega_body_rad_s;
      result.body_track.push_back(b);
    }
  }
  if (!lidar_only()) stationary_.update(x_.v.norm(), x_.bg);  // LiDAR-only: no IMU window, never stationary
  imu_.discard_before(state_ns_);
  if (!diverged.empty()) {
    status_ = LioStatus::Diverged;
    detail_ = with_mode("diverged: " + diverged);
  }
  result.state = make_state(x_, P_, state_ns_);
  if (!diverged.empty()) reset("diverged: " + diverged);
  result.processing_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

LioState Estimator::make_state(const NavState& x, const ErrorCovariance& P, int64_t stamp_ns) const {
  LioState s;
  s.stamp_ns = stamp_ns;
  s.R_world_body = Eigen::Quaterniond(x.R).normalized();
  s.p_world_body_m = x.p;
  s.v_world_m_s = x.v;
  if (!lidar_only()) {
    s.gyro_bias_rad_s = x.bg;
    s.acc_bias_m_s2 = x.ba;
    s.gravity_world_m_s2 = x.g;
  } else {
    s.gravity_world_m_s2.setZero();  // not observed without an IMU (the world is the first scan's body frame)
  }
  s.mode = mode_;
  // The filter's rotation error is on the right (body frame); the published one is in the world frame:
  // R Exp(d_body) = Exp(R d_body) R.
  Eigen::Matrix<double, 6, 6> J = Eigen::Matrix<double, 6, 6>::Identity();
  J.topLeftCorner<3, 3>() = x.R;
  s.covariance_rot_pos = J * P.topLeftCorner<6, 6>() * J.transpose();
  s.status = status_;
  s.stationary = stationary_.stationary();
  s.detail = detail_;
  s.T_imu_lidar.linear() = x.R_il;
  s.T_imu_lidar.translation() = x.t_il;
  return s;
}

LioState Estimator::latest() const {
  if (!initialised_) {
    LioState s;
    s.status = status_;
    s.mode = mode_;
    s.detail = detail_;
    s.stamp_ns = imu_.empty() ? 0 : imu_.newest_ns();
    s.T_imu_lidar = T_imu_lidar_;
    return s;
  }
  // LiDAR-only: nothing measures the motion between scans; the last update is the latest state.
  if (lidar_only()) return make_state(x_, P_, state_ns_);
  NavState x = x_;
  ErrorCovariance P = P_;
  const int64_t to = std::max(state_ns_, imu_.newest_ns());
  propagate_through(x, P, state_ns_, to, imu_, noise_, nullptr);
  return make_state(x, P, to);
}

void Estimator::reset(const std::string& why) {
  ++stats_.resets;
  initialised_ = false;
  map_.clear();
  map_empty_ = true;
  initialiser_.reset();
  stationary_.reset();
  status_ = LioStatus::Initialising;
  reset_reason_ = "re-initialising (" + why + ")";
  // auto decides again: an IMU that arrived since is taken, else LiDAR-only after lio.no_imu_after_s.
  if (config_.motion_model == MotionModel::kAuto && lidar_only()) {
    mode_ = LioMode::Undecided;
    detail_ = reset_reason_ + "; waiting for IMU";
    return;
  }
  if (lidar_only()) {
    // Tracking starts again at the next scan (start_lidar_only).
    detail_ = with_mode(reset_reason_ + "; restarting at the next scan");
    return;
  }
  detail_ = reset_reason_ + "; hold the rig still";
  // IMU already received after the last state time starts the new static window.
  const int64_t from = state_ns_;
  for (const ImuSample& s : imu_.samples()) {
    if (s.stamp_ns <= from) continue;
    stationary_.add_imu(s);
    if (!initialised_) feed_initialiser(s);
  }
}

EstimatorStats Estimator::stats() const {
  EstimatorStats s = stats_;
  s.imu_buffered = imu_.size();
  s.map_points = map_.point_count();
  s.map_voxels = map_.voxel_count();
  return s;
}

}  // namespace thermolio::lio
