#include "sim/rig/DefaultRig.hpp"

#include <cmath>
#include <numbers>

namespace thermolio::sim {

rig::RigCalibration default_rig() {
  constexpr double kDeg = std::numbers::pi / 180.0;
  // A Livox Avia with its built-in IMU at the factory offset, as a daemon without a rig file has it.
  rig::RigCalibration rig = rig::lidar_only_rig();

  camera::CameraIntrinsics& k = rig.camera.intrinsics;
  k.width_px = 640;
  k.height_px = 512;
  // Paper Table 1: FoV 88.5 x 73.2 deg over 640 x 512 px: half width over tan(half FoV).
  k.fx_px = 320.0 / std::tan(44.25 * kDeg);  // 328.3 px
  k.fy_px = 256.0 / std::tan(36.6 * kDeg);   // 344.6 px
  // Image centre in OpenCV's pixel convention (centre of pixel (0, 0) at 0, 0).
  k.cx_px = 319.5;
  k.cy_px = 255.5;
  // Mild barrel distortion typical of a wide-angle LWIR lens: -8.6 % radial at the image corners (normalised
  // radius 1.22, about 35 px), tangential terms from a slightly tilted sensor.
  k.k1 = -0.08;
  k.k2 = 0.015;
  k.p1 = 0.0004;
  k.p2 = -0.0003;
  k.k3 = 0.0;

  // DN = K L(T) + B over 8-14 um: L is 15.2 W/(m^2 sr) at -40 C, 49.4 at 20 C, 215.7 at 150 C, so -40..150 C
  // spans DN 5800..55900 of 16 bits, and NETD 35 mK (dL/dT = 0.79 at 20 C) is about 7 DN.
  rig.camera.radiometry.gain_k = 250.0;
  rig.camera.radiometry.offset_b = 2000.0;
  rig.camera.radiometry.band_min_um = 8.0;
  rig.camera.radiometry.band_max_um = 14.0;
  rig.camera.radiometry.default_emissivity = 0.95;

  // Camera 10 cm to the right of the LiDAR (y = -0.10), 2 cm behind and 3 cm lower, looking the same way,
  // with the small mounting misalignment a printed bracket has (0.4, -0.6, 0.8 deg roll/pitch/yaw) so that
  // calibration tools never see the exactly axis-aligned case.
  const Eigen::Vector3d camera_in_lidar_m(-0.02, -0.10, -0.03);
  const Eigen::Isometry3d mount = rig::make_transform(Eigen::Vector3d::Zero(), 0.4, -0.6, 0.8);
  // Camera orientation in LiDAR coordinates: R_lidar_cam = R_mount * R_optical^T.
  Eigen::Isometry3d T_lidar_cam = Eigen::Isometry3d::Identity();
  T_lidar_cam.linear() = mount.linear() * rig::optical_from_lidar_rotation().transpose();
  T_lidar_cam.translation() = camera_in_lidar_m;
  rig.T_cam_lidar = T_lidar_cam.inverse();
  return rig;
}

}  // namespace thermolio::sim
