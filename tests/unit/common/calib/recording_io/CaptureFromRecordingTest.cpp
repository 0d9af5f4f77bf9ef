// capture_from_recording against the simulator's ground truth: the recording is made in-process by
// sim::record_run (calibration scene, static tripod), so where every LiDAR point and pixel must land and
// what temperature each pixel must read follow from the scene, the trajectory and the truth rig.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>

#include "common/calib/recording_io/CaptureFromRecording.hpp"
#include "common/camera/PinholeCamera.hpp"
#include "common/mcap/McapError.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "sim/app/SimRuns.hpp"
#include "sim/app/SimulatedWorld.hpp"

namespace thermolio::calib {
namespace {

constexpr double kDurationS = 2.0;
constexpr double kFrameRateHz = 10.0;

sim::SimOptions calibration_options(const std::string& path, double frame_rate_hz) {
  sim::SimOptions o;
  o.world.scene = "calibration";
  o.world.trajectory = "calib-tripod";
  o.duration_s = kDurationS;
  o.thermal_frame_rate_hz = frame_rate_hz;
  o.record_path = path;
  o.seed = 7;
  return o;
}

class CaptureFromRecordingTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                     ("calib_capture_test_" + std::to_string(::getpid())));
    std::filesystem::create_directories(*dir_);
    options_ = new sim::SimOptions(calibration_options((*dir_ / "calib.mcap").string(), kFrameRateHz));
    sim::record_run(*options_);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete options_;
    delete dir_;
  }
  static std::filesystem::path* dir_;
  static sim::SimOptions* options_;
};
std::filesystem::path* CaptureFromRecordingTest::dir_ = nullptr;
sim::SimOptions* CaptureFromRecordingTest::options_ = nullptr;

TEST_F(CaptureFromRecordingTest, PointsLieOnTheSceneSurfaces) {
  const rig::RigCalibration truth = sim::simulated_rig(*options_);
  const StaticCapture c = capture_from_recording(options_->record_path, truth.camera.radiometry);
  // Avia: 240 000 shots/s; rays into the sky return nothing.
  EXPECT_GT(c.points_lidar_m.size(), 200'000u);
  EXPECT_EQ(c.points_lidar_m.size(), c.reflectivity.size());
  EXPECT_GT(c.lidar_duration_s, kDurationS - 0.05);
  EXPECT_LE(c.lidar_duration_s, kDurationS);

  const sim::SimulatedWorld world(options_->world, truth);
  const Eigen::Isometry3d T_world_lidar = world.T_world_lidar(0.0);  // the tripod does not move
  std::vector<double> distances;
  for (std::size_t i = 0; i < c.points_lidar_m.size(); i += 97) {
    const Eigen::Vector3d p = T_world_lidar * c.points_lidar_m[i].cast<double>();
    const auto closest = world.caster().closest_point(p.cast<float>(), 1.0f);
    distances.push_back(closest ? closest->distance_m : 1.0);
  }
  std::sort(distances.begin(), distances.end());
  // Range noise 2 cm along the beam: the distance to the surface is at most that (less at grazing angles).
  EXPECT_LT(distances[distances.size() / 2], 0.02);
  EXPECT_LT(distances[distances.size() * 99 / 100], 0.08);
}

TEST_F(CaptureFromRecordingTest, MeanImageReadsTheTrueTemperatures) {
  const rig::RigCalibration truth = sim::simulated_rig(*options_);
  const StaticCapture c = capture_from_recording(options_->record_path, truth.camera.radiometry);
  EXPECT_EQ(c.frames, std::size_t(std::llround(kDurationS * kFrameRateHz)));
  ASSERT_EQ(c.mean_dn.cols, truth.camera.intrinsics.width_px);
  ASSERT_EQ(c.mean_dn.rows, truth.camera.intrinsics.height_px);

  // Through the truth: each pixel's ray from the camera's true pose, the surface it hits, that surface's
  // true temperature and emissivity, and what the simulated camera's true radiometry makes of it.
  const sim::SimulatedWorld world(options_->world, truth);
  const radiometry::RadiometricModel model(truth.camera.radiometry);
  const camera::PinholeCamera camera(truth.camera.intrinsics);
  const Eigen::Isometry3d T_world_cam = world.T_world_cam(0.0);
  const auto now = world.field().at(world.time_of_day_h(0.0));
  int checked = 0;
  double worst = 0;
  for (int v = 40; v < c.mean_dn.rows - 40; v += 23) {
    for (int u = 40; u < c.mean_dn.cols - 40; u += 23) {
      const auto ray_cam = camera.unproject({double(u), double(v)});
      ASSERT_TRUE(ray_cam);
      const Eigen::Vector3f origin = T_world_cam.translation().cast<float>();
      const Eigen::Vector3f dir = (T_world_cam.linear() * *ray_cam).normalized().cast<float>();
      const sim::RayHit hit = world.caster().intersect({origin, dir});
      if (!hit.hit()) continue;
      const sim::SurfaceSample s = now.sample(hit);
      if (s.specular) continue;  // glass mirrors whatever its reflected ray meets
      // Only pixels inside a face: the 4 neighbours at 2 px must see the same surface (no edge blur).
      bool interior = true;
      for (const auto& [du, dv] : {std::pair{2, 0}, {-2, 0}, {0, 2}, {0, -2}}) {
        const auto r = camera.unproject({double(u + du), double(v + dv)});
        const sim::RayHit h =
            world.caster().intersect({origin, (T_world_cam.linear() * *r).normalized().cast<float>()});
        interior = interior && h.surface_id == hit.surface_id && h.normal.dot(hit.normal) > 0.999f;
      }
      if (!interior) continue;
      const double reflected_c = hit.normal.z() > 0.5f ? now.sky_temperature_c() : now.ambient_temperature_c();
      const double expected_c =
          model.temperature_from_dn(model.dn_from_scene(s.temperature_c, s.emissivity, reflected_c));
      worst = std::max(worst, std::abs(double(c.temperature_c(v, u)) - expected_c));
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
  // NETD 35 mK over 20 frames (8 mK) and the 16-bit rounding of each frame.
  EXPECT_LT(worst, 0.06);
}

TEST_F(CaptureFromRecordingTest, WindowSelectsFramesAndPoints) {
  const rig::RigCalibration truth = sim::simulated_rig(*options_);
  CaptureConfig config;
  config.start_s = 0.5;
  config.duration_s = 1.0;
  config.min_lidar_span_s = 0.5;
  const StaticCapture c = capture_from_recording(options_->record_path, truth.camera.radiometry, config);
  EXPECT_EQ(c.frames, 10u);
  EXPECT_NEAR(c.lidar_duration_s, 1.0, 0.01);
  EXPECT_EQ(c.end_ns - c.start_ns, 1'000'000'000);
}

TEST_F(CaptureFromRecordingTest, RefusesEmptyWindowsAndShortCaptures) {
  const rig::RigCalibration truth = sim::simulated_rig(*options_);
  CaptureConfig late;
  late.start_s = 100;
  EXPECT_THROW(capture_from_recording(options_->record_path, truth.camera.radiometry, late), CaptureError);
  CaptureConfig demanding;
  demanding.min_lidar_span_s = 5;
  try {
    capture_from_recording(options_->record_path, truth.camera.radiometry, demanding);
    FAIL() << "a 2 s recording gave a capture that needs 5 s";
  } catch (const CaptureError& e) {
    EXPECT_NE(std::string(e.what()).find("LiDAR data span"), std::string::npos) << e.what();
  }
  CaptureConfig bad;
  bad.duration_s = -1;
  try {
    capture_from_recording(options_->record_path, truth.camera.radiometry, bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("duration_s"), std::string::npos) << e.what();
  }
  EXPECT_THROW(capture_from_recording((*dir_ / "missing.mcap").string(), truth.camera.radiometry), mcap::McapError);
}

TEST_F(CaptureFromRecordingTest, RefusesARecordingWithoutThermal) {
  sim::SimOptions o = calibration_options((*dir_ / "lidar_only.mcap").string(), 0.0);
  o.duration_s = 0.5;
  sim::record_run(o);
  try {
    capture_from_recording(o.record_path, sim::simulated_rig(o).camera.radiometry);
    FAIL() << "a recording without raw/thermal gave a capture";
  } catch (const CaptureError& e) {
    EXPECT_NE(std::string(e.what()).find("raw/thermal"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace thermolio::calib
