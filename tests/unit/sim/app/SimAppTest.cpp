// The simulator's sensors against independent geometry: a test scene (wall.yaml: one wall 10 m ahead with
// two wet patches at known places) seen from a still tripod (hold.yaml).
//  - every LiDAR return, taken back to the world through the rig's extrinsics and the pose at its shot time,
//    lies on the wall, and the range noise has the configured sigma;
//  - the thermal frame shows each patch at the pixel where the PinholeCamera (checked against OpenCV in
//    test_camera) projects its centre through T_cam_lidar, and the DN there and on bare wall are the
//    imager's ideal DN of the true temperatures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "common/camera/PinholeCamera.hpp"
#include "sim/app/LivoxSetup.hpp"
#include "sim/app/SceneLidarSource.hpp"
#include "sim/app/SimOptions.hpp"
#include "sim/app/SimulatedSensors.hpp"
#include "sim/app/ThermalRenderer.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::sim {
namespace {

// A scene or trajectory file beside these tests.
std::string app_test_file(const std::string& name) {
  return thermolio::test::source_path("tests/unit/sim/app/" + name);
}

SimOptions options() {
  SimOptions o;
  o.world.scene = app_test_file("wall.yaml");
  o.world.trajectory = app_test_file("hold.yaml");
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

namespace thermolio::sim {
namespace {

// A detector pixel integrates its area: along the panel's top edge (warm panel below, wall above) the
// fraction of each column's radiance that is the panel's puts the edge where the lens projects it, to the
// 1/8 px of the four rotated-grid sub-rays. One ray per pixel centre would be off by up to half a pixel
// (0.25 px on average) and give no pixel between the two radiances.
struct EdgeError {
  double mean_px = 0, worst_px = 0;
  int columns = 0, mixed = 0;
};

// The panel's top edge located in each column of a noise-free frame from the panel's fraction of the
// radiance, against where the lens projects it.
EdgeError panel_edge_error(const EdgeSupersamplerConfig& edges, std::size_t* edge_pixels) {
  SimOptions o = options();
  o.world.scene = app_test_file("panel.yaml");
  o.thermal_netd_mk = 0.0;
  const SimulatedWorld world(o.world, simulated_rig(o));
  ThermalRenderer renderer(world, imager_config(o, world.rig().camera.intrinsics), edges);
  const int w = renderer.width_px(), h = renderer.height_px();
  std::vector<uint16_t> frame(size_t(w) * size_t(h));
  const double t = 2.0;
  renderer.render(t, frame);
  *edge_pixels = renderer.last_edge_pixels();

  const camera::PinholeCamera cam(world.rig().camera.intrinsics);
  const Eigen::Isometry3d T_cam_world = world.T_world_cam(t).inverse();
  const ThermalImager& imager = renderer.imager();
  const double k = imager.config().gain_dn_per_w_m2_sr, b = imager.config().offset_dn;
  const auto& table = imager.truth_model().table();
  const double l_wall = table.radiance_w_m2_sr(30.0), l_panel = table.radiance_w_m2_sr(40.0);
  // The true edge: the panel's top edge (z = 3, y in -3..3, x = 8) projected densely, short of its corners.
  std::vector<Eigen::Vector2d> edge;
  for (double y = -2.5; y <= 2.5; y += 1e-4) {
    const auto px = cam.project(T_cam_world * Eigen::Vector3d(8.0, y, 3.0));
    if (!px) throw std::runtime_error("the panel's edge is out of view");
    edge.push_back(*px);
  }
  std::sort(edge.begin(), edge.end(), [](const auto& a, const auto& c) { return a.x() < c.x(); });
  EdgeError r;
  double sum_abs = 0;
  for (int u = int(std::ceil(edge.front().x())) + 1; u < int(std::floor(edge.back().x())); ++u) {
    const auto it = std::lower_bound(edge.begin(), edge.end(), double(u),
                                     [](const Eigen::Vector2d& p, double x) { return p.x() < x; });
    const Eigen::Vector2d a = *(it - 1), c = *it;
    const double v_true = a.y() + (c.y() - a.y()) * (double(u) - a.x()) / (c.x() - a.x());
    // Rows from well above (wall) to well below (panel): the panel's fraction of each pixel, summed.
    const int v_top = int(std::floor(v_true)) - 3, v_bottom = int(std::floor(v_true)) + 3;
    if (v_top < 0 || v_bottom >= h) throw std::runtime_error("the panel's edge is too close to the border");
    double covered = 0;
    for (int v = v_top; v <= v_bottom; ++v) {
      const double l = (double(frame[size_t(v) * size_t(w) + size_t(u)]) - b) / k;
      const double f = (l - l_wall) / (l_panel - l_wall);
      covered += std::clamp(f, 0.0, 1.0);
      r.mixed += f > 0.05 && f < 0.95;
    }
    // The panel covers the rows from the edge down to the bottom of pixel v_bottom (v_bottom + 0.5).
    const double e = std::abs(double(v_bottom) + 0.5 - covered - v_true);
    sum_abs += e;
    r.worst_px = std::max(r.worst_px, e);
    ++r.columns;
  }
  r.mean_px = r.columns > 0 ? sum_abs / r.columns : 0.0;
  return r;
}

// A detector pixel integrates its area: along the panel's top edge (warm panel below, wall above) the
// panel's fraction of each column's radiance puts the edge where the lens projects it, to the 1/8 px of
// the four rotated-grid sub-rays. One ray per pixel centre is off by up to half a pixel (a quarter on
// average) and gives no pixel between the two radiances.
TEST(SimApp, EdgePixelsIntegrateTheirAreaSoTheEdgeIsWhereTheLensPutsIt) {
  std::size_t edge_pixels = 0;
  const EdgeError integrated = panel_edge_error({}, &edge_pixels);
  EXPECT_GT(edge_pixels, 400u);
  ASSERT_GT(integrated.columns, 150);
  EXPECT_GT(integrated.mixed, integrated.columns / 2);  // most columns have a pixel between the radiances
  EXPECT_LT(integrated.mean_px, 0.08) << "mean |edge error| over " << integrated.columns << " columns";
  EXPECT_LT(integrated.worst_px, 0.2);

  EdgeSupersamplerConfig centre_rays_only;
  centre_rays_only.enabled = false;
  const EdgeError centre = panel_edge_error(centre_rays_only, &edge_pixels);
  EXPECT_EQ(edge_pixels, 0u);
  EXPECT_EQ(centre.mixed, 0);
  EXPECT_GT(centre.mean_px, 0.15) << "one ray per pixel: the edge is only located to its pixel";
  std::printf("panel edge over %d columns: integrated mean %.3f px (worst %.3f), centre rays only mean %.3f px "
              "(worst %.3f)\n",
              integrated.columns, integrated.mean_px, integrated.worst_px, centre.mean_px, centre.worst_px);
}

}  // namespace
}  // namespace thermolio::sim
