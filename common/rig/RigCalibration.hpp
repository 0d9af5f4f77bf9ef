#pragma once
// The rig file: everything that ties the sensors of one rig together — camera intrinsics and radiometry,
// the LiDAR -> camera and LiDAR -> IMU extrinsics, the LiDAR model and the clock offsets the time sync
// applies. The calibration tools write it, the daemon and the simulator read it, and the simulator writes the
// one it used beside each run (its true device clocks go beside it, sim/rig/DeviceClockTruth.hpp).
//
// Frames (DESIGN.md): LiDAR and IMU x forward, y left, z up; camera optical z forward, x right, y down.
// T_cam_lidar maps a point from LiDAR into camera coordinates (p_cam = T_cam_lidar * p_lidar); T_imu_lidar
// maps LiDAR into IMU coordinates (FAST-LIO's extrinsic_T / extrinsic_R are this transform's translation and
// rotation). In the file a transform is `translation_m: [x, y, z]` and `rotation_xyzw: [qx, qy, qz, qw]`
// (Eigen's / ROS's component order, unit norm within 1e-6, stored normalised). The format is in
// common/rig/README.md.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>

#include "common/camera/CameraIntrinsics.hpp"
#include "common/config/ConfigSchema.hpp"
#include "common/radiometry/RadiometricParameters.hpp"

namespace thermolio::rig {

// The only rig format version this code reads and writes.
inline constexpr const char* kRigFormatVersion = "1";

// The rig file's keys are declared with the fields (config::key); the extrinsics are read in
// RigCalibration.cpp.
struct LidarCalibration {
  // Livox model: "mid70", "avia", "horizon" (others accepted: the file records what the rig carries).
  std::string model =
      config::key(&model, "model", "avia", "Livox model (mid70, avia, horizon, ...)", config::required);
  // Added by the time sync to the mapped host time of every LiDAR and IMU stamp (ClockSyncConfig's
  // fixed_offset_s): a measured constant latency. The Avia's IMU runs on the LiDAR's clock.
  double fixed_offset_s =
      config::key(&fixed_offset_s, "fixed_offset_s", 0.0, "Added to every mapped LiDAR and IMU stamp, s");
  bool operator==(const LidarCalibration&) const = default;
};

struct CameraCalibration {
  camera::CameraIntrinsics intrinsics = config::group(&intrinsics, "intrinsics", config::required);
  radiometry::RadiometricParameters radiometry = config::group(&radiometry, "radiometry", config::required);
  // As LidarCalibration::fixed_offset_s, for frame stamps.
  double fixed_offset_s =
      config::key(&fixed_offset_s, "fixed_offset_s", 0.0, "Added to every frame stamp, s");
  // Optional hints for finding the camera (empty: not given); the daemon config may override them.
  std::string serial = config::key(&serial, "serial", "", "Camera serial number (a hint)");
  std::string ip = config::key(&ip, "ip", "", "Camera IPv4 address (a hint)");
  bool operator==(const CameraCalibration&) const = default;
};

// Which calibration this is and where it came from (the file's optional `calibration:` section). A daemon
// bumps the revision on every calib-apply / calib-rollback, so every rig file it wrote, every
// thermolio/calibration sample and every log line can say which calibration was in force. A file without the
// section is revision 0 (never applied through a daemon).
struct CalibrationProvenance {
  int64_t revision = config::key(&revision, "revision", int64_t{0}, "Revision, 0 .. 1e12", config::required);
  // What produced the parameters ("thermolio-calib extrinsic --recording X").
  std::string source = config::key(&source, "source", "", "What produced the parameters");
  // Who applied it (the command's client), empty when never applied.
  std::string applied_by = config::key(&applied_by, "applied_by", "", "Who applied it");
  // ISO 8601 UTC, e.g. "2026-12-19T05:01:02Z"; empty when never applied.
  std::string applied_utc = config::key(&applied_utc, "applied_utc", "", "When it was applied, ISO 8601 UTC");
  // The revision it replaced in force; -1: none.
  int64_t replaces_revision =
      config::key(&replaces_revision, "replaces_revision", int64_t{-1}, "The revision it replaced; -1: none");
  bool operator==(const CalibrationProvenance&) const = default;
  // Whether the file needs the section at all (something differs from the defaults).
  bool is_set() const { return *this != CalibrationProvenance{}; }
};

// The largest revision accepted: far beyond any real use, small enough for every JSON reader's doubles.
inline constexpr int64_t kMaxCalibrationRevision = 1'000'000'000'000;

struct RigCalibration {
  std::string version = config::key(&version, "version", kRigFormatVersion,
                                    "Rig format version (this build reads \"1\")", config::required);
  CalibrationProvenance calibration = config::group(&calibration, "calibration");
  LidarCalibration lidar = config::group(&lidar, "lidar", config::required);
  CameraCalibration camera = config::group(&camera, "camera", config::required);
  Eigen::Isometry3d T_cam_lidar = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_imu_lidar = Eigen::Isometry3d::Identity();

  // Throws config::ConfigError(file, key, why) on an unknown key, a missing key, a wrong type or an invalid
  // value (non-positive focal length or image size, non-unit quaternion, bad band, emissivity outside
  // (0, 1], non-positive gain, an unsupported version).
  static RigCalibration load_file(const std::string& path);
  static RigCalibration from_yaml(const std::string& text, const std::string& source);

  // Commented YAML that from_yaml() reads back to exactly the same doubles (shortest round-trip text).
  // Throws ConfigError(source "rig", key, why) when the rig itself is invalid (see validate()).
  std::string to_yaml() const;
  // Writes to_yaml() to `path` (replaced atomically: written beside it, then renamed). Throws ConfigError
  // naming the path when it cannot be written.
  void save_file(const std::string& path) const;

  // The checks load applies, on a rig built in code; `source` names it in the message.
  void validate(const std::string& source = "rig") const;
};

// Equal within `tolerance` in every number (transforms compared element-wise as 4x4 matrices); strings and
// the presence of optional parts exactly.
bool approx_equal(const RigCalibration& a, const RigCalibration& b, double tolerance);

// The rig of a LiDAR without a camera, for a daemon that has no rig file and runs no camera (no camera
// driver, no thermal frames replayed): a Livox Avia whose built-in IMU sits at its factory offset (FAST-LIO's
// config/avia.yaml extrinsic_T, identity extrinsic_R). Its camera part is a placeholder nothing reads
// (1 x 1 px, unit focal length, K = 1, B = 0, identity T_cam_lidar); a camera needs a rig file.
RigCalibration lidar_only_rig();

// A transform from translation and rotation given as roll/pitch/yaw in degrees about the fixed x, y, z
// axes (R = Rz(yaw) Ry(pitch) Rx(roll)): how rigs and tests write transforms readably.
Eigen::Isometry3d make_transform(const Eigen::Vector3d& translation_m, double roll_deg, double pitch_deg,
                                 double yaw_deg);

// Rotation taking LiDAR/body axes (x fwd, y left, z up) into camera optical axes (z fwd, x right, y down):
// the T_cam_lidar rotation of a camera looking exactly where the LiDAR looks.
Eigen::Matrix3d optical_from_lidar_rotation();

}  // namespace thermolio::rig
