#include "daemon/calib/CalibrationPublisher.hpp"

namespace thermolio::daemon {

namespace {

thermolio_msg_Transform to_message(const Eigen::Isometry3d& T) {
  Eigen::Quaterniond q(T.linear());
  q.normalize();
  thermolio_msg_Transform m{};
  m.rotation = {q.w(), q.x(), q.y(), q.z()};
  m.translation_m = {T.translation().x(), T.translation().y(), T.translation().z()};
  return m;
}

}  // namespace

std::string calibration_version(const rig::RigCalibration& rig) {
  return "r" + std::to_string(rig.calibration.revision);
}

CalibrationPublisher::CalibrationPublisher(dds::Participant& participant, std::string device_id)
    : device_id_(std::move(device_id)), writer_(participant) {}

void CalibrationPublisher::publish(const rig::RigCalibration& rig, int64_t stamp_ns) {
  const std::string version = calibration_version(rig);
  const std::string yaml = rig.to_yaml();
  const camera::CameraIntrinsics& k = rig.camera.intrinsics;
  const radiometry::RadiometricParameters& r = rig.camera.radiometry;
  thermolio_msg_Calibration msg{};
  msg.device_id = dds::borrow(device_id_);
  msg.stamp_ns = stamp_ns;
  msg.version = dds::borrow(version);
  msg.camera.width_px = static_cast<uint32_t>(k.width_px);
  msg.camera.height_px = static_cast<uint32_t>(k.height_px);
  msg.camera.fx_px = k.fx_px;
  msg.camera.fy_px = k.fy_px;
  msg.camera.cx_px = k.cx_px;
  msg.camera.cy_px = k.cy_px;
  const double distortion[5] = {k.k1, k.k2, k.p1, k.p2, k.k3};
  for (int i = 0; i < 5; ++i) msg.camera.distortion[i] = distortion[i];
  msg.radiometric = {r.gain_k, r.offset_b, r.band_min_um, r.band_max_um, r.default_emissivity};
  msg.lidar_to_camera = to_message(rig.T_cam_lidar);
  msg.lidar_to_imu = to_message(rig.T_imu_lidar);
  msg.camera_time_offset_s = rig.camera.fixed_offset_s;
  msg.lidar_time_offset_s = rig.lidar.fixed_offset_s;
  msg.rig_yaml = dds::borrow(yaml);
  writer_.write(msg, stamp_ns);
}

}  // namespace thermolio::daemon
