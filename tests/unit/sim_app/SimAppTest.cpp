// The simulator's sensors against independent geometry: a test scene (wall.yaml: one wall 10 m ahead with
// two wet patches at known places) seen from a still tripod (hold.yaml).
//  - every LiDAR return, taken back to the world through the rig's extrinsics and the pose at its shot time,
//    lies on the wall, and the range noise has the configured sigma;
//  - the thermal frame shows each patch at the pixel where the PinholeCamera (checked against OpenCV in
//    test_camera) projects its centre through T_cam_lidar, and the DN there and on bare wall are the
//    imager's ideal DN of the true temperatures.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/camera/PinholeCamera.hpp"
#include "sim/app/LivoxSetup.hpp"
#include "sim/app/SceneLidarSource.hpp"
#include "sim/app/SimOptions.hpp"
#include "sim/app/SimulatedSensors.hpp"
#include "sim/app/ThermalRenderer.hpp"

namespace thermolio::sim {
namespace {

const std::string kDir = std::string(THERMOLIO_SOURCE_DIR) + "/tests/unit/sim_app/";

SimOptions options() {
  SimOptions o;
  o.world.scene = kDir + "wall.yaml";
  o.world.trajectory = kDir + "hold.yaml";
  return o;
}

TEST(SimApp, LidarReturnsLieOnTheWallThroughTheExtrinsics) {
  const SimOptions o = options();
  const SimulatedWorld world(o.world, simulated_rig(o));
  const LivoxSetup livox = livox_setup(o);
  SceneLidarSourceConfig exact;
  exact.range_noise_m = 0.0;
  SceneLidarSource points(world, livox.pattern, exact);
  std::vector<EmulatedReturn> out(96 * 50);
  points.fill(1000, 1, out);
  size_t hits = 0;
  for (size_t i = 0; i < out.size(); ++i) {
    if (!out[i].hit) continue;
    ++hits;
    const double t = points.pattern().time_of_point_s(1000 + i);
    const Eigen::Vector3d p = world.T_world_lidar(t) * Eigen::Vector3d(out[i].x_m, out[i].y_m, out[i].z_m);
    EXPECT_NEAR(p.x(), 10.0, 1e-3) << "shot " << i;  // the wall plane
    EXPECT_EQ(out[i].reflectivity, 75);                // 0.5 of the 150 full scale
  }
  // The Avia's +-35 x +-38.6 deg at 10 m stays within the 40 x 40 m wall: every shot returns.
  EXPECT_EQ(hits, out.size());
}

TEST(SimApp, RangeNoiseHasTheConfiguredSigma) {
  const SimOptions o = options();
  const SimulatedWorld world(o.world, simulated_rig(o));
  const LivoxSetup livox = livox_setup(o);
  SceneLidarSourceConfig exact, noisy;
  exact.range_noise_m = 0.0;
  noisy.range_noise_m = 0.02;
  SceneLidarSource a(world, livox.pattern, exact), b(world, livox.pattern, noisy);
  std::vector<EmulatedReturn> ra(96 * 200), rb(96 * 200);
  a.fill(0, 1, ra);
  b.fill(0, 1, rb);
  double sum = 0, sum2 = 0;
  for (size_t i = 0; i < ra.size(); ++i) {
    ASSERT_TRUE(ra[i].hit && rb[i].hit) << "shot " << i << " missed the wall";
    const double d = std::hypot(rb[i].x_m, rb[i].y_m, rb[i].z_m) - std::hypot(ra[i].x_m, ra[i].y_m, ra[i].z_m);
    sum += d;
    sum2 += d * d;
  }
  const double n = double(ra.size());
  const double mean = sum / n, sigma = std::sqrt(sum2 / n - mean * mean);
  // 19 200 draws: the standard error of sigma is ~0.5 %, of the mean 0.14 mm.
  EXPECT_NEAR(sigma, 0.02, 0.02 * 0.03);
  EXPECT_NEAR(mean, 0.0, 0.0006);
  // The same shot gets the same noise whatever the batch (the live emulator and --record agree).
  std::vector<EmulatedReturn> again(96);
  b.fill(96 * 7, 1, again);
  EXPECT_EQ(again[5].x_m, rb[96 * 7 + 5].x_m);
}

TEST(SimApp, ThermalFrameShowsThePatchesWhereTheCameraProjectsThem) {
  SimOptions o = options();
  o.thermal_netd_mk = 0.0;  // no temporal noise: DN is exactly the ideal DN, rounded
  const SimulatedWorld world(o.world, simulated_rig(o));
  ThermalRenderer renderer(world, imager_config(o, world.rig().camera.intrinsics));
  std::vector<uint16_t> frame(size_t(renderer.width_px()) * renderer.height_px());
  const double t = 2.0;
  renderer.render(t, frame);
  const camera::PinholeCamera cam(world.rig().camera.intrinsics);
  const Eigen::Isometry3d T_cam_world = world.T_world_cam(t).inverse();
  const auto dn_at = [&](const Eigen::Vector3d& world_point) {
    const auto px = cam.project(T_cam_world * world_point);
    EXPECT_TRUE(px.has_value());
    const int u = int(std::lround(px->x())), v = int(std::lround(px->y()));
    return double(frame[size_t(v) * size_t(renderer.width_px()) + size_t(u)]);
  };
  const ThermalImager& imager = renderer.imager();
  const double wall_dn = imager.ideal_dn({30.0, 1.0, 30.0});
  EXPECT_NEAR(dn_at({10.0, 0.0, 4.0}), wall_dn, 0.51);                            // bare wall
  EXPECT_NEAR(dn_at({10.0, 1.5, 2.5}), imager.ideal_dn({29.0, 1.0, 30.0}), 0.51);  // -1.0 C patch
  EXPECT_NEAR(dn_at({10.0, -2.0, 1.0}), imager.ideal_dn({28.0, 1.0, 30.0}), 0.51); // -2.0 C patch
  // and the patches are where they are, not a pixel-wide coincidence: 0.6 m off the centre is bare wall.
  EXPECT_NEAR(dn_at({10.0, 1.5, 3.1}), wall_dn, 0.51);
}

}  // namespace
}  // namespace thermolio::sim
