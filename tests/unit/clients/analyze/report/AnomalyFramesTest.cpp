// Which thermal frame shows an anomaly: the conditions of view_of() one at a time on a camera whose pose and
// intrinsics are known (a point straight ahead lands on the principal point), the weight preferring the
// nearer and the more head-on view, a line of sight blocked by a post and not by the wall the anomaly is on,
// and a recording that is no MCAP file refused by name.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "clients/analyze/report/AnomalyFrames.hpp"
#include "common/rig/RigCalibration.hpp"
#include "tests/unit/support/ScratchDir.hpp"

namespace thermolio::analyze::report {
namespace {

camera::CameraIntrinsics intrinsics() {
  camera::CameraIntrinsics k;
  k.width_px = 640;
  k.height_px = 512;
  k.fx_px = k.fy_px = 800;
  k.cx_px = 319.5;
  k.cy_px = 255.5;
  return k;
}

// The camera at `eye` looking along +x of the world (optical z = world x, optical x = world -y, y = world
// -z).
Eigen::Isometry3d looking_along_x(const Eigen::Vector3d& eye) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rig::optical_from_lidar_rotation().transpose();  // R_world_cam
  T.translation() = eye;
  return T;
}

TEST(AnomalyFrames, ViewOfEachConditionAndTheWeightsPreference) {
  const camera::PinholeCamera cam(intrinsics());
  const fusion::ObservationWeights weights{fusion::FusionConfig{}};
  const FrameChoiceConfig config;                                 // 15 m, 70 deg, 12 % margin
  const Eigen::Vector3d wall_normal = -Eigen::Vector3d::UnitX();  // a wall at x = 5 facing the camera
  const Eigen::Vector3d c(5, 0, 1);

  const FrameView ahead = view_of(c, wall_normal, looking_along_x({0, 0, 1}), 0, cam, weights, config);
  EXPECT_GT(ahead.weight, 0);
  EXPECT_NEAR(ahead.centroid_px.x(), 319.5, 1e-9);
  EXPECT_NEAR(ahead.centroid_px.y(), 255.5, 1e-9);
  EXPECT_NEAR(ahead.range_m, 5, 1e-12);
  EXPECT_NEAR(ahead.incidence_deg, 0, 1e-6);

  // Behind the camera, beyond the range, outside the margin (but inside the image), too oblique: weight 0.
  EXPECT_EQ(view_of(c, wall_normal, looking_along_x({10, 0, 1}), 0, cam, weights, config).weight, 0);
  EXPECT_EQ(view_of(c, wall_normal, looking_along_x({-11, 0, 1}), 0, cam, weights, config).weight, 0);
  // 0.9 m to the side at 5 m: 144 px off the centre, 175 px from the left edge; 0.12 x 640 = 77 px margin.
  const FrameView side = view_of(c, wall_normal, looking_along_x({0, -0.9, 1}), 0, cam, weights, config);
  EXPECT_GT(side.weight, 0);
  EXPECT_NEAR(side.centroid_px.x(), 319.5 - 800 * 0.9 / 5, 1e-9);
  // 1.7 m to the side: 272 px off, 47.5 px from the edge: in the image, inside the margin.
  const FrameView edge = view_of(c, wall_normal, looking_along_x({0, -1.7, 1}), 0, cam, weights, config);
  EXPECT_EQ(edge.weight, 0);
  EXPECT_NEAR(edge.centroid_px.x(), 319.5 - 800 * 1.7 / 5, 1e-9);
  const Eigen::Vector3d grazing = Eigen::Vector3d(-0.2, 1, 0).normalized();  // 78.7 deg from the view ray
  EXPECT_EQ(view_of(c, grazing, looking_along_x({0, 0, 1}), 0, cam, weights, config).weight, 0);

  // Nearer, more head-on and steadier views weigh more.
  const double far = view_of(c, wall_normal, looking_along_x({-5, 0, 1}), 0, cam, weights, config).weight;
  const Eigen::Vector3d slanted = Eigen::Vector3d(-1, 1, 0).normalized();  // 45 deg
  EXPECT_GT(ahead.weight, far);
  EXPECT_GT(ahead.weight, view_of(c, slanted, looking_along_x({0, 0, 1}), 0, cam, weights, config).weight);
  EXPECT_GT(ahead.weight,
            view_of(c, wall_normal, looking_along_x({0, 0, 1}), 2.0, cam, weights, config).weight);
}

TEST(AnomalyFrames, APostBlocksTheLineOfSightTheAnomalysOwnWallDoesNot) {
  std::vector<fusion::VoxelRecord> voxels;
  const auto add = [&voxels](float x, float y, float z) {
    fusion::VoxelRecord r;
    r.position_m = {x, y, z};
    voxels.push_back(r);
  };
  for (int i = 0; i < 200; ++i)  // a wall at x = 5, 4 m wide, 2 m high, 2 cm voxels
    for (int j = 0; j < 100; ++j) add(5.0f, -2.0f + 0.02f * i, 0.02f * j);
  for (int j = 0; j < 100; ++j) add(2.5f, 0.0f, 0.02f * j);  // a post at (2.5, 0)
  const OcclusionCells cells(voxels, 0.1);
  const Eigen::Vector3d anomaly(5, 0, 1);
  EXPECT_TRUE(cells.blocks({0, 0, 1}, anomaly, 0.2, 0.5));      // straight through the post
  EXPECT_FALSE(cells.blocks({0, -1, 1}, anomaly, 0.2, 0.5));    // past it
  EXPECT_FALSE(cells.blocks({3, -3.4, 1}, anomaly, 0.2, 0.5));  // 60 deg off the wall's normal, along it
  EXPECT_TRUE(cells.blocks({3, -3.4, 1}, anomaly, 0.2, 0.0));   // without the margin the wall itself blocks
  EXPECT_FALSE(cells.blocks({4.8, 0, 1}, anomaly, 0.2, 0.5));   // nearer than the margins
}

TEST(AnomalyFrames, ARecordingThatIsNoMcapFileIsRefusedByName) {
  test::ScratchDir dir("anomaly-frames");
  const std::filesystem::path file = dir.path() / "walk.mcap";
  std::ofstream(file) << "not an MCAP file, only text\n";
  try {
    recording_time_span(file);
    FAIL() << "no error";
  } catch (const RecordingError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  rig::RigCalibration rig;
  rig.camera.intrinsics = intrinsics();
  EXPECT_THROW(choose_anomaly_frames(file, "rig", {}, rig, {}, {}, {}, nullptr), RecordingError);
}

}  // namespace
}  // namespace thermolio::analyze::report
