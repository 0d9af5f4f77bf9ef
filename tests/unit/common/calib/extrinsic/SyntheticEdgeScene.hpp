#pragma once
// Synthetic truth for the extrinsic solver's tests: oriented boxes with a temperature per face in front of a
// wall, on a ground plane, under a cold sky (LiDAR frame: x forward, y left, z up; the sensor at the
// origin). From it: the thermal image a camera at a known T_cam_lidar sees (ray cast per sub-pixel through
// the distorted camera model, so edges are area-antialiased), the depth-continuous box edges a LiDAR sees
// (both faces facing the sensor, not occluded) sampled every few centimetres, and a dense cloud.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <optional>
#include <vector>

#include "common/calib/lidar_edges/LidarEdge.hpp"
#include "common/camera/CameraIntrinsics.hpp"

namespace thermolio::calib::test {

struct SceneBox {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // box frame -> LiDAR frame (centre, axes)
  Eigen::Vector3d half_m = Eigen::Vector3d::Ones();
  std::array<double, 6> face_temperature_c{};  // faces -x, +x, -y, +y, -z, +z of the box frame
};

struct SyntheticScene {
  std::vector<SceneBox> boxes;
  double wall_x_m = 12, wall_temperature_c = 12;
  double ground_z_m = -1.5, ground_temperature_c = 18;
  double sky_temperature_c = -20;
};

// Nine boxes over the field of view, each turning a corner to the sensor (three edges in three image
// directions per box, both faces of each seen at 35..65 deg incidence).
SyntheticScene calibration_scene();
// One tall box seen so that only vertical edges are depth-continuous LiDAR edges (for the degeneracy test:
// the thermal image keeps only vertical stripes too).
SyntheticScene vertical_edges_scene();

struct RayHit {
  double range_m = 0;
  double temperature_c = 0;
  int surface = 0;  // 6 * box + face, or kWall / kGround
};
constexpr int kWall = -1, kGround = -2;
std::optional<RayHit> cast_ray(const SyntheticScene& scene, const Eigen::Vector3d& origin,
                               const Eigen::Vector3d& unit_direction);

// The simulator's thermal camera model (sim/thermal/PixelRays.cpp) and the default rig's mounting.
camera::CameraIntrinsics test_camera();
Eigen::Isometry3d test_T_cam_lidar(const Eigen::Vector3d& camera_in_lidar_m = Eigen::Vector3d(-0.02, -0.10, -0.03));

// Mean over supersample x supersample rays per pixel where the rays through the pixel's corners do not all
// see the same surface (elsewhere the pixel shows one plane at one temperature), plus Gaussian noise of
// netd_k (0: none).
cv::Mat1f render_thermal(const SyntheticScene& scene, const camera::CameraIntrinsics& intrinsics,
                         const Eigen::Isometry3d& T_cam_lidar, int supersample, double netd_k, std::uint32_t seed);

// Box edges with both faces towards the sensor, sampled every spacing_m where the LiDAR (and the camera at
// T_cam_lidar) sees them. only_vertical keeps the edges along the LiDAR z axis.
LidarEdges scene_edges(const SyntheticScene& scene, const Eigen::Isometry3d& T_cam_lidar, double spacing_m,
                       bool only_vertical = false);

// Perturbs each edge point by the LiDAR noise of Eq. 7 (range and bearing), seeded.
void add_lidar_noise(LidarEdges& edges, double bearing_sigma_rad, double range_sigma_m, std::uint32_t seed);

// Points where a grid of LiDAR rays hits the scene.
std::vector<Eigen::Vector3f> scene_cloud(const SyntheticScene& scene, double step_deg);

// The rotation by angle_deg about a random axis and a translation of translation_m in a random direction,
// applied as a left perturbation of T.
Eigen::Isometry3d perturbed(const Eigen::Isometry3d& T, double angle_deg, double translation_m, std::uint32_t seed);

}  // namespace thermolio::calib::test

namespace thermolio::calib::test {

// The calibration scene seen by the test camera at the default mounting, rendered once per test program
// (4 x 4 rays per pixel, 10 mK of noise: a 15 s mean of NETD-35 mK frames), with its LiDAR edges every 4 cm.
struct DefaultView {
  SyntheticScene scene;
  camera::CameraIntrinsics intrinsics;
  Eigen::Isometry3d T_cam_lidar;
  cv::Mat1f temperature_c;
  LidarEdges lidar_edges;
};
const DefaultView& default_view();

}  // namespace thermolio::calib::test
