#pragma once
// The LiDAR-inertial odometry pipeline (a FAST-LIO2-class iterated error-state Kalman filter; the paper's
// Sec. 3.4): it only wires the stages together, each in its own file —
//   IMU samples -> ImuBuffer; until initialised StaticInitialiser (gravity, gyro bias, world frame)
//   per scan: propagate_through (Eq. 14-15) to the scan end -> deskew_to_end -> voxel_downsample ->
//             IteratedUpdate against the VoxelMap (first scan after init: seeds the map instead) ->
//             divergence checks -> map insert + recentre -> StationaryDetector
// LiDAR-only (LioConfig::motion_model constant_velocity, or auto with no IMU sample within
// lio.no_imu_after_s of the first scan; ConstantVelocity.hpp): no static period to wait for, tracking starts
// at the first scan; per scan the constant-velocity prediction to the scan end -> the same deskew, update
// and map. IMU samples are then ignored (counted); under auto a reset() decides again (LioPipeline resets
// when an IMU starts late). The detail of every state says "LiDAR-only (constant velocity)".
// Frames: body = IMU; world = gravity-aligned at initialisation (z up, origin at the body, yaw 0 = the
// body's heading then); LiDAR-only: the body's frame at the first scan. Stamps: int64 ns on the host clock,
// as the raw topics carry them.
// Not thread-safe: one thread feeds it and calls process().
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "common/lio/ImuBuffer.hpp"
#include "common/lio/ImuIntegration.hpp"
#include "common/lio/IteratedUpdate.hpp"
#include "common/lio/LioConfig.hpp"
#include "common/lio/LioState.hpp"
#include "common/lio/LioTypes.hpp"
#include "common/lio/StaticInitialiser.hpp"
#include "common/lio/StationaryDetector.hpp"
#include "common/lio/VoxelMap.hpp"

namespace thermolio::lio {

struct EstimatorStats {
  uint64_t imu_samples = 0;
  uint64_t imu_dropped = 0;        // out of order, duplicate or non-finite
  uint64_t imu_gaps = 0;           // gaps longer than imu_max_gap_s
  uint64_t imu_ignored = 0;        // LiDAR-only: samples not used
  uint64_t scans_processed = 0;    // scans that went through propagation (tracking)
  uint64_t scans_skipped = 0;      // before initialisation ended
  uint64_t scans_dropped = 0;      // waited too long for IMU (max_queued_scans)
  uint64_t resets = 0;             // re-initialisations (divergence or reset())
  std::size_t imu_buffered = 0;    // samples held (bounded: the state coasts on the IMU without LiDAR)
  std::size_t map_points = 0;
  std::size_t map_voxels = 0;
};

class Estimator {
 public:
  // Throws std::invalid_argument for a config validate() refuses or a non-rigid T_imu_lidar.
  Estimator(LioConfig config, const Eigen::Isometry3d& T_imu_lidar);

  void add_imu(const ImuSample& sample);  // time order expected; out-of-order/duplicates dropped & counted
  void add_scan(Scan scan);               // queued until IMU covers scan.end_ns
  // Runs every queued scan whose IMU coverage is complete, in order. Scans before the end of
  // initialisation, or dropped while waiting for IMU, come back with status Initialising and no points.
  std::vector<ScanResult> process();
  // The last update propagated with the IMU to the newest IMU sample (status and detail as now).
  LioState latest() const;
  // Back to Initialising (re-initialisation without restart): the map is cleared, the next static period
  // of the IMU starts tracking again.
  void reset(const std::string& why);

  LioStatus status() const { return status_; }
  LioMode mode() const { return mode_; }
  const std::string& detail() const { return detail_; }
  EstimatorStats stats() const;
  const VoxelMap& map() const { return map_; }
  const LioConfig& config() const { return config_; }

 private:
  void feed_initialiser(const ImuSample& s);
  void start_tracking(const StaticInitialisation& init);
  void start_lidar_only(int64_t stamp_ns);
  // auto: LiDAR-only once the queued scans span lio.no_imu_after_s without an IMU sample.
  void decide_mode();
  bool lidar_only() const { return mode_ == LioMode::LidarOnlyConstantVelocity; }
  // LiDAR-only: every detail says so.
  std::string with_mode(const std::string& detail) const;
  ScanResult process_scan(const Scan& scan);
  // track_ -> deskewed_, deskewed_points_, downsampled_, downsampled_xyz_
  void deskew_and_downsample(const Scan& scan);
  ScanResult untracked_result(const Scan& scan) const;
  LioState make_state(const NavState& x, const ErrorCovariance& P, int64_t stamp_ns) const;
  std::string divergence(const UpdateReport& report);

  LioConfig config_;
  ImuNoise noise_;
  ImuNoise cv_noise_;  // the constant-velocity model's (ConstantVelocity.hpp)
  ImuBuffer imu_;
  StaticInitialiser initialiser_;
  StationaryDetector stationary_;
  IteratedUpdate update_;
  VoxelMap map_;
  std::deque<Scan> scans_;

  bool initialised_ = false;
  NavState x_;
  ErrorCovariance P_ = ErrorCovariance::Identity();
  int64_t state_ns_ = 0;
  double gravity_norm_m_s2_ = 9.81;
  LioStatus status_ = LioStatus::NotStarted;
  LioMode mode_ = LioMode::Undecided;
  std::string detail_ = "waiting for IMU";
  std::string reset_reason_;
  bool map_empty_ = true;
  int poor_scans_ = 0;
  EstimatorStats stats_;
  Eigen::Isometry3d T_imu_lidar_;

  // Scratch reused per scan.
  std::vector<ImuPose> track_;
  std::vector<Eigen::Vector3f> deskewed_;
  std::vector<LidarPoint> deskewed_points_;
  std::vector<LidarPoint> downsampled_;
  std::vector<Eigen::Vector3f> downsampled_xyz_;
  std::vector<LidarPoint> map_points_;
  std::vector<Eigen::Vector3f> world_;
};

}  // namespace thermolio::lio
