#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "common/camera/PinholeCamera.hpp"
#include "common/rig/RigCalibration.hpp"

namespace thermolio::rig {
namespace {

std::string temp_path(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("thermolio_rig_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// A valid rig with distortion and no short decimals (the paper's numbers are sim/rig's default_rig, tested in
// tests/unit/sim/rig): a camera of the paper's field of view from the common factory.
RigCalibration example_rig() {
  RigCalibration rig;
  rig.camera.intrinsics =
      camera::intrinsics_from_field_of_view(640, 512, 88.5, 73.2, {-0.08, 0.015, 0.0004, -0.0003});
  rig.camera.radiometry.gain_k = 250.0;
  rig.camera.radiometry.offset_b = 2000.0;
  Eigen::Isometry3d T_lidar_cam = Eigen::Isometry3d::Identity();
  T_lidar_cam.linear() = make_transform(Eigen::Vector3d::Zero(), 0.4, -0.6, 0.8).linear() *
                         optical_from_lidar_rotation().transpose();
  T_lidar_cam.translation() = Eigen::Vector3d(-0.02, -0.10, -0.03);
  rig.T_cam_lidar = T_lidar_cam.inverse();
  rig.T_imu_lidar.translation() = Eigen::Vector3d(0.04165, 0.02326, -0.0284);
  return rig;
}

RigCalibration truth_rig() {
  RigCalibration rig = example_rig();
  rig.lidar.fixed_offset_s = 1e-4;
  rig.camera.fixed_offset_s = -2.5e-3;
  rig.camera.serial = "MV-CI003 \"sim\"";
  rig.camera.ip = "127.0.0.1";
  // An arbitrary rotation whose quaternion has no short decimal form.
  rig.T_imu_lidar = make_transform(Eigen::Vector3d(0.1 / 3.0, -std::sqrt(2.0) / 100, 1e-7), 1.1, -2.2, 3.3);
  return rig;
}

// Replaces the first line matching `pattern` (a regex over one line) by `replacement`.
std::string edit(std::string text, const std::string& pattern, const std::string& replacement) {
  const std::string out =
      std::regex_replace(text, std::regex(pattern), replacement, std::regex_constants::format_first_only);
  EXPECT_NE(out, text) << "pattern not found: " << pattern;
  return out;
}

void expect_error(const std::string& text, const std::string& key, const std::string& what) {
  try {
    RigCalibration::from_yaml(text, "rig-under-test.yaml");
    ADD_FAILURE() << "no error for " << key;
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.source(), "rig-under-test.yaml");
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(RigCalibration, SaveLoadRoundTripIsExactWithinTolerance) {
  const RigCalibration rig = truth_rig();
  const std::string path = temp_path("rig.yaml");
  rig.save_file(path);
  const RigCalibration back = RigCalibration::load_file(path);
  EXPECT_TRUE(approx_equal(rig, back, 1e-12));
  // Everything but the rotations (which pass through a quaternion) is bit-exact.
  EXPECT_EQ(back.camera.intrinsics, rig.camera.intrinsics);
  EXPECT_EQ(back.camera.radiometry, rig.camera.radiometry);
  EXPECT_EQ(back.lidar.fixed_offset_s, rig.lidar.fixed_offset_s);
  EXPECT_EQ(back.camera.serial, rig.camera.serial);
  EXPECT_EQ(back.T_imu_lidar.translation(), rig.T_imu_lidar.translation());
  // Saving the loaded rig again changes nothing beyond the last bit of a quaternion component.
  EXPECT_TRUE(approx_equal(RigCalibration::from_yaml(back.to_yaml(), "again"), back, 1e-15));
  // approx_equal is not trivially true.
  RigCalibration other = back;
  other.T_cam_lidar.translation().x() += 1e-9;
  EXPECT_FALSE(approx_equal(rig, other, 1e-12));
  other = back;
  other.camera.serial.clear();
  EXPECT_FALSE(approx_equal(rig, other, 1e-12));
}

TEST(RigCalibration, OptionalPartsMayBeOmitted) {
  const RigCalibration rig = example_rig();
  const std::string text = rig.to_yaml();
  EXPECT_EQ(text.find("serial"), std::string::npos);
  EXPECT_EQ(text.find("calibration:"), std::string::npos);
  const RigCalibration back = RigCalibration::from_yaml(text, "default");
  EXPECT_TRUE(approx_equal(rig, back, 1e-12));
}

TEST(RigCalibration, LidarOnlyRigIsTheAviaWithAPlaceholderCamera) {
  const RigCalibration rig = lidar_only_rig();
  EXPECT_EQ(rig.lidar.model, "avia");
  // Avia IMU: axes parallel, LiDAR origin at FAST-LIO's extrinsic_T in IMU coordinates.
  EXPECT_TRUE(rig.T_imu_lidar.linear().isIdentity(0));
  EXPECT_TRUE(rig.T_imu_lidar.inverse().translation().isApprox(Eigen::Vector3d(-0.04165, -0.02326, 0.0284)));
  EXPECT_EQ(rig.camera.intrinsics.width_px, 1);
  EXPECT_EQ(rig.camera.intrinsics.height_px, 1);
  EXPECT_NO_THROW(rig.validate());
  EXPECT_TRUE(approx_equal(RigCalibration::from_yaml(rig.to_yaml(), "lidar-only"), rig, 1e-15));
}

TEST(RigCalibration, TrueClocksAreNoPartOfARigFile) {
  // The simulator's device clocks are its truth (sim/rig/DeviceClockTruth.hpp), written beside the rig.
  const std::string good = truth_rig().to_yaml();
  expect_error(edit(good, "  model: .*", "  model: \"avia\"\n  true_clock: {offset_s: 1.0, drift_ppm: 2.0}"),
               "lidar.true_clock", "unknown key");
}

TEST(RigCalibration, ErrorsNameFileAndKey) {
  const std::string good = truth_rig().to_yaml();
  ASSERT_NO_THROW(RigCalibration::from_yaml(good, "x"));
  expect_error(edit(good, "    fx_px: .*", "    fx_px: 0.0"), "camera.intrinsics.fx_px", "positive");
  expect_error(edit(good, "    fy_px: .*", "    fy_px: -300"), "camera.intrinsics.fy_px", "positive");
  expect_error(edit(good, "    fx_px: .*", "    fx_px: abc"), "camera.intrinsics.fx_px", "number");
  expect_error(edit(good, "    width_px: .*", "    width_px: 640.5"), "camera.intrinsics.width_px",
               "integer");
  expect_error(edit(good, "    fx_px: .*", "    fx_px: [1, 2]"), "camera.intrinsics.fx_px", "number");
  expect_error(edit(good, "    rotation_xyzw: .*", "    rotation_xyzw: [0, 0, 0, 1.01]"),
               "extrinsics.T_cam_lidar.rotation_xyzw", "norm");
  expect_error(edit(good, "    rotation_xyzw: .*", "    rotation_xyzw: [0, 0, 1]"),
               "extrinsics.T_cam_lidar.rotation_xyzw", "4 numbers");
  expect_error(edit(good, "    translation_m: .*", "    translation_m: [0, .nan, 1]"),
               "extrinsics.T_cam_lidar.translation_m[1]", "not a number");
  expect_error(edit(good, "  model: .*", "  model: \"avia\"\n  modle: mid70"), "lidar.modle", "unknown key");
  expect_error(edit(good, "version: .*", "version: \"2\""), "version", "unsupported");
  expect_error(edit(good, "    gain_k: .*", "    gain_k: 0"), "camera.radiometry.gain_k", "positive");
  expect_error(edit(good, "    band_max_um: .*", "    band_max_um: 7"), "camera.radiometry.band_max_um",
               "greater");
  expect_error(edit(good, "    default_emissivity: .*", "    default_emissivity: 1.5"),
               "camera.radiometry.default_emissivity", "(0, 1]");
  expect_error(edit(good, "\nlidar:", "\nextra: 1\nlidar:"), "extra", "unknown key");
  expect_error(edit(good, "  T_imu_lidar:", "  T_imu_lidar_typo:"), "extrinsics.T_imu_lidar", "missing");
  expect_error("version: [", "", "not valid YAML");
  expect_error("- 1\n- 2\n", "", "mapping");
}

TEST(RigCalibration, LoadFileErrorsNameThePath) {
  const std::string missing = temp_path("does-not-exist.yaml");
  try {
    RigCalibration::load_file(missing);
    ADD_FAILURE();
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.source(), missing);
  }
  RigCalibration bad = example_rig();
  bad.camera.intrinsics.fx_px = -1;
  EXPECT_THROW(bad.save_file(temp_path("bad.yaml")), config::ConfigError);
  EXPECT_FALSE(std::filesystem::exists(temp_path("bad.yaml")));
  EXPECT_THROW(example_rig().save_file(temp_path("no/such/dir/rig.yaml")), config::ConfigError);
}

TEST(RigCalibration, MakeTransformIsFixedAxisRollPitchYaw) {
  const Eigen::Isometry3d T = make_transform(Eigen::Vector3d(1, 2, 3), 0, 0, 90);
  EXPECT_TRUE((T.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  const Eigen::Isometry3d P = make_transform(Eigen::Vector3d::Zero(), 0, 90, 0);
  // Positive pitch about y (left) turns x forward to pointing down.
  EXPECT_TRUE((P.linear() * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitZ()));
}

}  // namespace
}  // namespace thermolio::rig

namespace thermolio::rig {
namespace {

TEST(RigCalibration, MeasuredSpectralResponseRoundTripsAndIsValidated) {
  RigCalibration rig = example_rig();
  rig.camera.radiometry.response_wavelengths_um = {7.4, 8.1, 9.0, 12.7, 13.9, 14.6};
  rig.camera.radiometry.response_relative = {0.0, 0.62, 0.95, 1.0, 0.55, 0.0};
  const std::string text = rig.to_yaml();
  const RigCalibration back = RigCalibration::from_yaml(text, "x");
  EXPECT_EQ(back.camera.radiometry, rig.camera.radiometry);
  EXPECT_TRUE(approx_equal(back, rig, 1e-12));
  RigCalibration other = back;
  other.camera.radiometry.response_relative[2] = 0.9;
  EXPECT_FALSE(approx_equal(back, other, 1e-12));
  // A decreasing wavelength or a count mismatch is named.
  auto error_of = [](const std::string& yaml) {
    try {
      (void)RigCalibration::from_yaml(yaml, "bad.yaml");
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  std::string bad = text;
  bad.replace(bad.find("7.4"), 3, "9.5");
  EXPECT_NE(error_of(bad).find("camera.radiometry.spectral_response"), std::string::npos) << error_of(bad);
  bad = text;
  bad.replace(bad.find("0.62, "), 6, "");
  EXPECT_NE(error_of(bad).find("camera.radiometry.spectral_response.relative"), std::string::npos)
      << error_of(bad);
}

TEST(RigCalibration, CalibrationRevisionRoundTripsAndIsOptional) {
  RigCalibration rig = example_rig();
  // Without provenance the file has no calibration section and reads back as revision 0.
  EXPECT_EQ(rig.to_yaml().find("calibration:"), std::string::npos);
  EXPECT_EQ(RigCalibration::from_yaml(rig.to_yaml(), "x").calibration, CalibrationProvenance{});
  rig.calibration.revision = 7;
  rig.calibration.source = "thermolio-calib extrinsic \"quoted\"\n--recording a.mcap";
  rig.calibration.applied_by = "calib-host-42";
  rig.calibration.applied_utc = "2026-12-19T05:01:02Z";
  rig.calibration.replaces_revision = 6;
  const RigCalibration back = RigCalibration::from_yaml(rig.to_yaml(), "x");
  EXPECT_EQ(back.calibration, rig.calibration);
  EXPECT_TRUE(approx_equal(back, rig, 1e-12));
  RigCalibration other = back;
  other.calibration.revision = 8;
  EXPECT_FALSE(approx_equal(back, other, 1.0)) << "the revision is compared exactly";
}

TEST(RigCalibration, CalibrationRevisionErrorsNameTheKey) {
  RigCalibration rig = example_rig();
  rig.calibration.revision = 3;
  rig.calibration.replaces_revision = 2;
  const std::string text = rig.to_yaml();
  expect_error(edit(text, "  revision: 3", "  revision: -1"), "calibration.revision", "must be in 0 ..");
  expect_error(edit(text, "  revision: 3", "  revision: 10000000000000"), "calibration.revision", "must be in 0 ..");
  expect_error(edit(text, "  revision: 3", "  revision: 2.5"), "calibration.revision", "");
  expect_error(edit(text, "  replaces_revision: 2", "  replaces_revision: 3"), "calibration.replaces_revision",
               "below calibration.revision");
  expect_error(edit(text, "  replaces_revision: 2", "  replaced: 2"), "calibration.replaced", "");
  // Built in code, the same checks apply.
  rig.calibration.replaces_revision = 5;
  EXPECT_THROW(rig.to_yaml(), config::ConfigError);
}

}  // namespace
}  // namespace thermolio::rig
