#include "common/rig/RigCalibration.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "common/radiometry/SpectralResponse.hpp"

namespace thermolio::rig {

using config::ConfigError;

namespace {

constexpr double kQuaternionNormTolerance = 1e-6;

using config::format_double;
using config::quote_yaml;

// A transform as the file writes it: translation and unit quaternion.
struct TransformText {
  std::array<double, 3> translation_m =
      config::key(&translation_m, "translation_m", {0.0, 0.0, 0.0}, "[x, y, z], m", config::required);
  std::array<double, 4> rotation_xyzw = config::key(&rotation_xyzw, "rotation_xyzw", {0.0, 0.0, 0.0, 1.0},
                                                    "Unit quaternion [qx, qy, qz, qw]", config::required);

  Eigen::Isometry3d to_transform(const std::string& source, const std::string& key) const {
    const auto& q = rotation_xyzw;
    Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);  // Eigen's constructor takes w first
    const double norm = quat.norm();
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      throw ConfigError(source, key + ".rotation_xyzw",
                        "quaternion norm is " + format_double(norm) + "; expected 1 (within 1e-6)");
    }
    quat.normalize();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = quat.toRotationMatrix();
    T.translation() = Eigen::Vector3d(translation_m[0], translation_m[1], translation_m[2]);
    return T;
  }
};

// The rig file: the rig's own keys, and the extrinsics section its transforms are written in.
struct RigFile {
  RigCalibration rig = config::group(&rig, "");
  TransformText T_cam_lidar = config::group(&T_cam_lidar, "extrinsics.T_cam_lidar", config::required);
  TransformText T_imu_lidar = config::group(&T_imu_lidar, "extrinsics.T_imu_lidar", config::required);
};

void write_transform(std::ostringstream& out, const std::string& name, const Eigen::Isometry3d& T,
                     const std::string& comment) {
  Eigen::Quaterniond q(T.linear());
  q.normalize();
  const Eigen::Vector3d t = T.translation();
  out << "  # " << comment << "\n";
  out << "  " << name << ":\n";
  out << "    translation_m: [" << format_double(t.x()) << ", " << format_double(t.y()) << ", "
      << format_double(t.z()) << "]\n";
  out << "    rotation_xyzw: [" << format_double(q.x()) << ", " << format_double(q.y()) << ", "
      << format_double(q.z()) << ", " << format_double(q.w()) << "]\n";
}

[[noreturn]] void invalid(const std::string& source, const std::string& key, const std::string& why) {
  throw ConfigError(source, key, why);
}

void check_transform(const std::string& source, const std::string& key, const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) invalid(source, key, "transform has non-finite elements");
  const Eigen::Matrix3d R = T.linear();
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0) {
    invalid(source, key, "rotation is not orthonormal with determinant +1");
  }
}

}  // namespace

void RigCalibration::validate(const std::string& source) const {
  if (version != kRigFormatVersion) {
    invalid(
        source, "version",
        "unsupported version '" + version + "'; this build reads \"" + std::string(kRigFormatVersion) + "\"");
  }
  if (lidar.model.empty()) invalid(source, "lidar.model", "must not be empty");
  if (calibration.revision < 0 || calibration.revision > kMaxCalibrationRevision) {
    invalid(source, "calibration.revision",
            "must be in 0 .. " + std::to_string(kMaxCalibrationRevision) + ", got " +
                std::to_string(calibration.revision));
  }
  if (calibration.replaces_revision != -1 &&
      (calibration.replaces_revision < 0 || calibration.replaces_revision >= calibration.revision)) {
    invalid(source, "calibration.replaces_revision",
            "must be -1 (none) or a revision below calibration.revision (" + std::to_string(calibration.revision) +
                "), got " + std::to_string(calibration.replaces_revision));
  }
  auto finite = [&](const std::string& key, double v) {
    if (!std::isfinite(v)) invalid(source, key, "must be finite");
  };
  finite("lidar.fixed_offset_s", lidar.fixed_offset_s);
  finite("camera.fixed_offset_s", camera.fixed_offset_s);
  const camera::CameraIntrinsics& k = camera.intrinsics;
  if (k.width_px <= 0) invalid(source, "camera.intrinsics.width_px", "must be positive");
  if (k.height_px <= 0) invalid(source, "camera.intrinsics.height_px", "must be positive");
  if (!(k.fx_px > 0) || !std::isfinite(k.fx_px))
    invalid(source, "camera.intrinsics.fx_px", "focal length must be positive");
  if (!(k.fy_px > 0) || !std::isfinite(k.fy_px))
    invalid(source, "camera.intrinsics.fy_px", "focal length must be positive");
  finite("camera.intrinsics.cx_px", k.cx_px);
  finite("camera.intrinsics.cy_px", k.cy_px);
  finite("camera.intrinsics.k1", k.k1);
  finite("camera.intrinsics.k2", k.k2);
  finite("camera.intrinsics.p1", k.p1);
  finite("camera.intrinsics.p2", k.p2);
  finite("camera.intrinsics.k3", k.k3);
  const radiometry::RadiometricParameters& r = camera.radiometry;
  if (!(r.gain_k > 0) || !std::isfinite(r.gain_k))
    invalid(source, "camera.radiometry.gain_k", "must be positive (DN per W/(m^2 sr))");
  finite("camera.radiometry.offset_b", r.offset_b);
  if (!(r.band_min_um > 0) || !std::isfinite(r.band_min_um))
    invalid(source, "camera.radiometry.band_min_um", "must be positive");
  if (!(r.band_max_um > r.band_min_um) || !std::isfinite(r.band_max_um)) {
    invalid(source, "camera.radiometry.band_max_um", "must be finite and greater than band_min_um");
  }
  if (!(r.default_emissivity > 0 && r.default_emissivity <= 1)) {
    invalid(source, "camera.radiometry.default_emissivity", "must be in (0, 1]");
  }
  if (!r.response_wavelengths_um.empty() || !r.response_relative.empty()) {
    try {
      (void)radiometry::SpectralResponse::tabulated(r.response_wavelengths_um, r.response_relative);
    } catch (const std::invalid_argument& e) {
      invalid(source, "camera.radiometry.spectral_response", e.what());
    }
  }
  check_transform(source, "extrinsics.T_cam_lidar", T_cam_lidar);
  check_transform(source, "extrinsics.T_imu_lidar", T_imu_lidar);
}

RigCalibration RigCalibration::from_yaml(const std::string& text, const std::string& source) {
  RigFile file;
  config::ConfigSchema schema;
  schema.add_group("", &file);
  schema.load_yaml(text, source);
  RigCalibration& rig = file.rig;
  const radiometry::RadiometricParameters& r = rig.camera.radiometry;
  if (r.response_relative.size() != r.response_wavelengths_um.size()) {
    throw ConfigError(source, "camera.radiometry.spectral_response.relative",
                      "expected a list of " + std::to_string(r.response_wavelengths_um.size()) +
                          " numbers (one per wavelength_um), got " +
                          std::to_string(r.response_relative.size()));
  }
  rig.T_cam_lidar = file.T_cam_lidar.to_transform(source, "extrinsics.T_cam_lidar");
  rig.T_imu_lidar = file.T_imu_lidar.to_transform(source, "extrinsics.T_imu_lidar");
  rig.validate(source);
  return rig;
}

RigCalibration RigCalibration::load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot open the rig file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return from_yaml(text.str(), path);
}

std::string RigCalibration::to_yaml() const {
  validate("rig");
  const camera::CameraIntrinsics& k = camera.intrinsics;
  const radiometry::RadiometricParameters& r = camera.radiometry;
  std::ostringstream out;
  out << "# Thermo-LIO rig calibration (format: common/rig/README.md).\n"
         "# Frames: LiDAR and IMU x forward, y left, z up; camera optical z forward, x right, y down.\n"
         "version: "
      << quote_yaml(version) << "\n\n";
  if (calibration.is_set()) {
    const CalibrationProvenance& p = calibration;
    out << "# Which calibration this is: a daemon bumps the revision on every calib-apply / calib-rollback.\n";
    out << "calibration:\n";
    out << "  revision: " << p.revision << "\n";
    if (!p.source.empty()) out << "  source: " << quote_yaml(p.source) << "\n";
    if (!p.applied_by.empty()) out << "  applied_by: " << quote_yaml(p.applied_by) << "\n";
    if (!p.applied_utc.empty()) out << "  applied_utc: " << quote_yaml(p.applied_utc) << "\n";
    if (p.replaces_revision >= 0) out << "  replaces_revision: " << p.replaces_revision << "\n";
    out << "\n";
  }
  out << "lidar:\n";
  out << "  model: " << quote_yaml(lidar.model) << "\n";
  out << "  # Added to every mapped LiDAR/IMU stamp by the time sync (the IMU runs on the LiDAR's clock).\n";
  out << "  fixed_offset_s: " << format_double(lidar.fixed_offset_s) << "\n";
  out << "\ncamera:\n";
  if (!camera.serial.empty()) out << "  serial: " << quote_yaml(camera.serial) << "\n";
  if (!camera.ip.empty()) out << "  ip: " << quote_yaml(camera.ip) << "\n";
  out << "  fixed_offset_s: " << format_double(camera.fixed_offset_s) << "\n";
  out << "  # Pinhole + OpenCV distortion (k1, k2, p1, p2, k3); pixel (0, 0) is the centre of the top-left "
         "pixel.\n";
  out << "  intrinsics:\n";
  out << "    width_px: " << k.width_px << "\n";
  out << "    height_px: " << k.height_px << "\n";
  out << "    fx_px: " << format_double(k.fx_px) << "\n";
  out << "    fy_px: " << format_double(k.fy_px) << "\n";
  out << "    cx_px: " << format_double(k.cx_px) << "\n";
  out << "    cy_px: " << format_double(k.cy_px) << "\n";
  out << "    k1: " << format_double(k.k1) << "\n";
  out << "    k2: " << format_double(k.k2) << "\n";
  out << "    p1: " << format_double(k.p1) << "\n";
  out << "    p2: " << format_double(k.p2) << "\n";
  out << "    k3: " << format_double(k.k3) << "\n";
  out << "  # DN = gain_k * L(T) + offset_b, L = blackbody band radiance in W/(m^2 sr) (paper section "
         "3.2).\n";
  out << "  radiometry:\n";
  out << "    gain_k: " << format_double(r.gain_k) << "\n";
  out << "    offset_b: " << format_double(r.offset_b) << "\n";
  out << "    band_min_um: " << format_double(r.band_min_um) << "\n";
  out << "    band_max_um: " << format_double(r.band_max_um) << "\n";
  out << "    default_emissivity: " << format_double(r.default_emissivity) << "\n";
  if (!r.response_wavelengths_um.empty()) {
    out << "    # Measured relative spectral response (linear between knots); the band above documents it.\n";
    out << "    spectral_response:\n";
    for (const auto& [key, values] : {std::pair{"wavelength_um", &r.response_wavelengths_um},
                                      std::pair{"relative", &r.response_relative}}) {
      out << "      " << key << ": [";
      for (std::size_t i = 0; i < values->size(); ++i) out << (i ? ", " : "") << format_double((*values)[i]);
      out << "]\n";
    }
  }
  out << "\nextrinsics:\n";
  write_transform(out, "T_cam_lidar", T_cam_lidar, "p_cam = T_cam_lidar * p_lidar");
  write_transform(out, "T_imu_lidar", T_imu_lidar, "p_imu = T_imu_lidar * p_lidar (FAST-LIO extrinsic_T/R)");
  return out.str();
}

void RigCalibration::save_file(const std::string& path) const {
  const std::string text = to_yaml();
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ConfigError(path, "", "cannot open the rig file for writing");
    out << text;
    out.flush();
    if (!out) throw ConfigError(path, "", "write error");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw ConfigError(path, "", "cannot replace the rig file: " + ec.message());
  }
}

bool approx_equal(const RigCalibration& a, const RigCalibration& b, double tol) {
  auto near = [tol](double x, double y) { return std::abs(x - y) <= tol; };
  const camera::CameraIntrinsics& ka = a.camera.intrinsics;
  const camera::CameraIntrinsics& kb = b.camera.intrinsics;
  const radiometry::RadiometricParameters& ra = a.camera.radiometry;
  const radiometry::RadiometricParameters& rb = b.camera.radiometry;
  return a.version == b.version && a.calibration == b.calibration && a.lidar.model == b.lidar.model &&
         near(a.lidar.fixed_offset_s, b.lidar.fixed_offset_s) && a.camera.serial == b.camera.serial &&
         a.camera.ip == b.camera.ip && near(a.camera.fixed_offset_s, b.camera.fixed_offset_s) &&
         ka.width_px == kb.width_px && ka.height_px == kb.height_px && near(ka.fx_px, kb.fx_px) &&
         near(ka.fy_px, kb.fy_px) && near(ka.cx_px, kb.cx_px) && near(ka.cy_px, kb.cy_px) &&
         near(ka.k1, kb.k1) && near(ka.k2, kb.k2) && near(ka.p1, kb.p1) && near(ka.p2, kb.p2) &&
         near(ka.k3, kb.k3) && near(ra.gain_k, rb.gain_k) && near(ra.offset_b, rb.offset_b) &&
         near(ra.band_min_um, rb.band_min_um) && near(ra.band_max_um, rb.band_max_um) &&
         near(ra.default_emissivity, rb.default_emissivity) &&
         ra.response_wavelengths_um.size() == rb.response_wavelengths_um.size() &&
         ra.response_relative.size() == rb.response_relative.size() &&
         std::equal(ra.response_wavelengths_um.begin(), ra.response_wavelengths_um.end(),
                    rb.response_wavelengths_um.begin(), near) &&
         std::equal(ra.response_relative.begin(), ra.response_relative.end(), rb.response_relative.begin(),
                    near) &&
         (a.T_cam_lidar.matrix() - b.T_cam_lidar.matrix()).cwiseAbs().maxCoeff() <= tol &&
         (a.T_imu_lidar.matrix() - b.T_imu_lidar.matrix()).cwiseAbs().maxCoeff() <= tol;
}

Eigen::Isometry3d make_transform(const Eigen::Vector3d& translation_m, double roll_deg, double pitch_deg,
                                 double yaw_deg) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(yaw_deg * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_deg * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_deg * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = translation_m;
  return T;
}

Eigen::Matrix3d optical_from_lidar_rotation() {
  // Rows are the optical axes written in LiDAR coordinates: x_cam = right = -y_lidar, y_cam = down =
  // -z_lidar, z_cam = forward = x_lidar.
  Eigen::Matrix3d R;
  R << 0, -1, 0,  //
      0, 0, -1,   //
      1, 0, 0;
  return R;
}

RigCalibration lidar_only_rig() {
  RigCalibration rig;
  rig.lidar.model = "avia";
  // Livox Avia: the built-in IMU's axes are parallel to the LiDAR's, and the LiDAR origin lies at
  // (0.04165, 0.02326, -0.0284) m in the IMU frame — FAST-LIO's config/avia.yaml extrinsic_T with identity
  // extrinsic_R, i.e. the IMU sits at (-0.04165, -0.02326, 0.0284) m in LiDAR coordinates.
  rig.T_imu_lidar = Eigen::Isometry3d::Identity();
  rig.T_imu_lidar.translation() = Eigen::Vector3d(0.04165, 0.02326, -0.0284);
  // The placeholder camera: valid, so the rig can be shown and replaced (calib-apply), and never used.
  camera::CameraIntrinsics& k = rig.camera.intrinsics;
  k.width_px = 1;
  k.height_px = 1;
  k.fx_px = 1.0;
  k.fy_px = 1.0;
  rig.camera.radiometry.gain_k = 1.0;
  rig.camera.radiometry.offset_b = 0.0;
  return rig;
}

}  // namespace thermolio::rig
