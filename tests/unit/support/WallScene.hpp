#pragma once
// Test support: a rig in front of a wall whose temperature is analytic. The wall is the plane x = 5 m in the
// world, its surface temperature truth_c(p) a linear function of position. Thermal frames are rendered by
// casting every pixel's ray (the rig's true camera) onto the wall and turning its temperature into DN by the
// rig's true radiometric model with the fusion's emissivity and reflected temperature; LIO scans are grids of
// wall points with their times spread over the scan and the IMU-rate body track. The rig is the simulator's
// (sim/rig): the fusion stage's, the fusion pipeline's and the calibration tests share it.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/camera/PinholeCamera.hpp"
#include "common/fusion/FusionConfig.hpp"
#include "common/fusion/FusionPipeline.hpp"
#include "common/lio/LioState.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "common/rig/RigCalibration.hpp"
#include "sim/rig/DefaultRig.hpp"

namespace thermolio::test {

inline constexpr int64_t kEpochNs = 1'796'000'000'000'000'000;  // a 2026 host stamp
inline constexpr int64_t kMs = 1'000'000;
inline constexpr double kWallX = 5.0;

inline double truth_c(const Eigen::Vector3d& p) { return 25.0 + 1.5 * p.y() + 0.8 * p.z(); }

struct WallScene {
  rig::RigCalibration rig = sim::default_rig();
  Eigen::Isometry3d T_cam_body = rig.T_cam_lidar * rig.T_imu_lidar.inverse();
  radiometry::RadiometricModel radiometry{rig.camera.radiometry};  // the camera's true radiometry
  fusion::FusionConfig fusion;
  std::vector<Eigen::Vector3d> rays;  // per pixel, camera frame (the true camera model)

  WallScene() {
    const camera::PinholeCamera camera(rig.camera.intrinsics);
    const auto& k = rig.camera.intrinsics;
    rays.resize(std::size_t(k.width_px) * k.height_px);
    for (int v = 0; v < k.height_px; ++v) {
      for (int u = 0; u < k.width_px; ++u) rays[std::size_t(v) * k.width_px + u] = *camera.unproject({u, v});
    }
  }

  // The fusion pipeline for this rig (its true camera and radiometry) and the scene's fusion settings,
  // deterministic: no wall-clock timeouts, the data decides.
  fusion::FusionPipelineConfig pipeline_config(const std::string& session_id) const {
    fusion::FusionPipelineConfig c;
    c.fusion = fusion;
    c.intrinsics = rig.camera.intrinsics;
    c.radiometry = rig.camera.radiometry;
    c.T_cam_body = T_cam_body;
    c.session_id = session_id;
    c.wall_clock_timeouts = false;
    return c;
  }

  // The image (DN, row-major) the camera sees from body pose T_world_body; pixels that miss the wall see a
  // sky at the reflected temperature.
  std::vector<uint16_t> render_dn(const Eigen::Isometry3d& T_world_body) const {
    std::vector<uint16_t> dn(rays.size());
    const Eigen::Isometry3d T_world_cam = T_world_body * T_cam_body.inverse();
    const Eigen::Vector3d o = T_world_cam.translation();
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Eigen::Vector3d d = T_world_cam.linear() * rays[i];
      double temperature = fusion.reflected_temperature_c;
      if (d.x() > 1e-6) temperature = truth_c(o + d * ((kWallX - o.x()) / d.x()));
      const double value =
          radiometry.dn_from_scene(temperature, fusion.emissivity, fusion.reflected_temperature_c);
      dn[i] = uint16_t(std::clamp(std::lround(value), 0L, 65535L));
    }
    return dn;
  }
};

// The rig walking sideways (+y) at speed_m_s from the origin at kEpochNs.
inline Eigen::Isometry3d walking_pose(int64_t t_ns, double speed_m_s) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, speed_m_s * double(t_ns - kEpochNs) * 1e-9, 0);
  return T;
}

// Scan k of the walking rig covers [k, k + 1) x 100 ms: a grid of wall points, each measured at its own time,
// and (when tracking) the 200 Hz body track.
inline lio::ScanResult wall_scan(int k, double speed_m_s, lio::LioStatus status = lio::LioStatus::Tracking) {
  lio::ScanResult r;
  const int64_t start = kEpochNs + k * 100 * kMs, end = start + 100 * kMs;
  r.state.stamp_ns = end;
  r.state.status = status;
  const Eigen::Isometry3d T_end = walking_pose(end, speed_m_s);
  r.state.p_world_body_m = T_end.translation();
  r.state.R_world_body = Eigen::Quaterniond(T_end.linear());
  r.map_seeded = k == 0;
  const int ny = 41, nz = 31, n = ny * nz;
  for (int i = 0; i < n; ++i) {
    const double y = -2.0 + 0.1 * (i % ny) + T_end.translation().y(), z = -1.5 + 0.1 * (i / ny);
    r.world_points_m.emplace_back(float(kWallX), float(y), float(z));
    r.intensity.push_back(float(i % 200));
    const int64_t t = start + int64_t((i + 0.5) / n * 100 * kMs);
    r.point_time_s.push_back(float(double(t - end) * 1e-9));
  }
  if (status == lio::LioStatus::Tracking) {
    for (int64_t t = start; t <= end; t += 5 * kMs) {
      lio::TimedBodyPose p;
      p.stamp_ns = t;
      const Eigen::Isometry3d T = walking_pose(t, speed_m_s);
      p.p_world_body_m = T.translation();
      p.q_world_body = Eigen::Quaterniond(T.linear());
      r.body_track.push_back(p);
    }
  }
  return r;
}

// The scene of the fusion pipeline's and the fusion stage's tests: the rig walking sideways at 0.5 m/s past
// the wall, poses and scans of that walk.
struct WalkingWallScene : WallScene {
  static constexpr double kSpeedMS = 0.5;
  static Eigen::Isometry3d T_world_body(int64_t t_ns) { return walking_pose(t_ns, kSpeedMS); }
  static lio::ScanResult scan(int k, lio::LioStatus status = lio::LioStatus::Tracking) {
    return wall_scan(k, kSpeedMS, status);
  }
};

}  // namespace thermolio::test
