// FrameFusion against frames rendered independently of it: per pixel, the ray through camera::PinholeCamera
// ::unproject is intersected with the scene (a wall plane, a box pillar) and the true surface temperature
// turned into DN with RadiometricModel::dn_from_scene; LiDAR-like points are cast from a LiDAR origin beside
// the camera (so it sees wall the camera cannot: the parallax that makes occlusion matter). Checks: wall
// temperatures within 0.01 degC; weights equal the product of the analytic incidence / range / border / blur
// factors; behind the pillar no point is painted (analytic segment-box test), while the visible wall is;
// the same with lens distortion; the counts add up; bad input throws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/fusion/FrameFusion.hpp"
#include "common/fusion/SurfaceNormals.hpp"
#include "common/util/Angles.hpp"

namespace thermolio::fusion {
namespace {

using util::kRadPerDeg;
constexpr double kEmissivity = 0.95;
constexpr double kReflectedC = 20.0;

radiometry::RadiometricModel radiometric_model() {
  radiometry::RadiometricParameters p;
  p.gain_k = 250.0;  // the default rig's calibration
  p.offset_b = 2000.0;
  return radiometry::RadiometricModel(p);
}

camera::CameraIntrinsics intrinsics(bool distorted) {
  if (!distorted) return camera::intrinsics_from_field_of_view(640, 512, 32.0, 26.0);
  auto in =
      camera::intrinsics_from_field_of_view(640, 512, 45.0, 37.0, {-0.22, 0.06, 0.0015, -0.001, -0.008});
  in.cx_px += 4.3;
  in.cy_px -= 3.1;
  return in;
}

// Optical frame (z forward, x right, y down) looking along yaw/pitch in a z-up world.
Eigen::Matrix3d look_rotation(double yaw_deg, double pitch_deg) {
  const Eigen::Vector3d forward(std::cos(pitch_deg * kRadPerDeg) * std::cos(yaw_deg * kRadPerDeg),
                                std::cos(pitch_deg * kRadPerDeg) * std::sin(yaw_deg * kRadPerDeg),
                                std::sin(pitch_deg * kRadPerDeg));
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d R;
  R << right, down, forward;
  return R;
}

struct Box {
  Eigen::Vector3d lo, hi;
};

// Ray-box slab test: entry parameter in (t_min, t_max), or nullopt.
std::optional<double> ray_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& b, double t_min,
                              double t_max) {
  double t0 = t_min, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d(a)) < 1e-15) {
      if (o(a) < b.lo(a) || o(a) > b.hi(a)) return std::nullopt;
      continue;
    }
    double ta = (b.lo(a) - o(a)) / d(a), tb = (b.hi(a) - o(a)) / d(a);
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

struct Scene {
  double wall_x_m = 7.0;  // the wall is the plane x = wall_x_m, facing -x
  std::optional<Box> pillar;
  double pillar_c = 40.0;
  double wall_temperature_c(const Eigen::Vector3d& q) const {
    return 18.0 + 4.0 * std::sin(0.9 * q.y()) + 1.5 * q.z();
  }
  // First hit along o + t d (t > 0): point, temperature, and whether it is the pillar.
  bool cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, Eigen::Vector3d& hit, double& temperature_c,
            bool& on_pillar) const {
    double t = std::numeric_limits<double>::infinity();
    if (std::abs(d.x()) > 1e-12) {
      const double tw = (wall_x_m - o.x()) / d.x();
      if (tw > 0) t = tw;
    }
    on_pillar = false;
    if (pillar) {
      if (auto tb = ray_box(o, d, *pillar, 1e-9, t)) {
        t = *tb;
        on_pillar = true;
      }
    }
    if (!std::isfinite(t)) return false;
    hit = o + t * d;
    temperature_c = on_pillar ? pillar_c : wall_temperature_c(hit);
    return true;
  }
};

struct ViewRig {
  camera::PinholeCamera camera;
  radiometry::RadiometricModel model = radiometric_model();
  Eigen::Isometry3d T_world_cam = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_cam_body = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_world_body = Eigen::Isometry3d::Identity();
  std::vector<uint16_t> dn;

  ViewRig(bool distorted, double yaw_deg, double pitch_deg) : camera(intrinsics(distorted)) {
    T_world_cam.linear() = look_rotation(yaw_deg, pitch_deg);
    T_world_cam.translation() = Eigen::Vector3d(0.3, -0.2, 1.6);
    // Body (IMU): x forward, y left, z up, the camera 8 cm above and a little off, slightly rotated.
    Eigen::Matrix3d R_cam_body;
    R_cam_body << 0, -1, 0, 0, 0, -1, 1, 0, 0;
    T_cam_body.linear() =
        Eigen::AngleAxisd(0.02, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix() * R_cam_body;
    T_cam_body.translation() = Eigen::Vector3d(0.04, -0.08, 0.05);
    T_world_body = T_world_cam * T_cam_body;
  }

  void render(const Scene& scene) {
    const int w = camera.width_px(), h = camera.height_px();
    dn.assign(static_cast<std::size_t>(w) * h, 0);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const auto ray = camera.unproject(Eigen::Vector2d(u, v));
        ASSERT_TRUE(ray);
        Eigen::Vector3d hit;
        double temperature = 0;
        bool on_pillar = false;
        ASSERT_TRUE(
            scene.cast(T_world_cam.translation(), T_world_cam.linear() * *ray, hit, temperature, on_pillar));
        const double value = model.dn_from_scene(temperature, kEmissivity, kReflectedC);
        dn[static_cast<std::size_t>(v) * w + u] =
            static_cast<uint16_t>(std::clamp(std::round(value), 0.0, 65535.0));
      }
    }
  }
  ThermalImageView view() const { return {camera.width_px(), camera.height_px(), dn.data(), 0}; }

  FusionConfig config() const {
    FusionConfig c;
    c.emissivity = kEmissivity;
    c.reflected_temperature_c = kReflectedC;
    return c;
  }

  // Border distance of a world point's pixel (nullopt off the image), through PinholeCamera.
  std::optional<double> border_px(const Eigen::Vector3d& q) const {
    const auto pixel = camera.project(T_world_cam.inverse() * q);
    if (!pixel) return std::nullopt;
    return std::min({pixel->x() + 0.5, camera.width_px() - 0.5 - pixel->x(), pixel->y() + 0.5,
                     camera.height_px() - 0.5 - pixel->y()});
  }
};

void expect_counts_add_up(const FrameFusionStats& s) {
  EXPECT_EQ(s.candidates,
            s.behind_or_outside + s.occluded + s.beside_edge + s.rejected_weight + s.rejected_radiometry +
                s.observed);
}

struct Cloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<double> truth_c;
  std::vector<uint8_t> on_pillar;
};

// LiDAR-like points: rays through random pixels (60 px beyond the border too) from `origin`, first hits.
Cloud cast_points(const ViewRig& s, const Scene& scene, const Eigen::Vector3d& origin, int count,
                  uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-60.0, s.camera.width_px() + 60.0),
      v(-60.0, s.camera.height_px() + 60.0);
  Cloud c;
  while (static_cast<int>(c.points.size()) < count) {
    const auto ray = s.camera.unproject(Eigen::Vector2d(u(rng), v(rng)));
    if (!ray) continue;
    Eigen::Vector3d hit;
    double temperature = 0;
    bool pillar = false;
    if (!scene.cast(origin, s.T_world_cam.linear() * *ray, hit, temperature, pillar)) continue;
    c.points.push_back(hit.cast<float>());
    // The float position is what the fusion sees; its truth is the field there.
    c.truth_c.push_back(pillar ? scene.pillar_c : scene.wall_temperature_c(hit.cast<float>().cast<double>()));
    c.on_pillar.push_back(pillar);
  }
  return c;
}

void wall_temperatures(bool distorted) {
  ViewRig s(distorted, 14.0, 4.0);
  Scene scene;
  s.render(scene);
  const Cloud cloud = cast_points(s, scene, s.T_world_cam.translation(), 30000, 5);
  const FrameFusion fusion(s.camera, s.model, s.T_cam_body, s.config());
  const std::vector<uint8_t> paint(cloud.points.size(), 1);
  std::vector<Observation> out;
  const auto stats = fusion.fuse(s.view(), s.T_world_body, 0.0, cloud.points, {}, paint, out);
  expect_counts_add_up(stats);
  EXPECT_EQ(stats.observed, out.size());
  EXPECT_EQ(stats.candidates, cloud.points.size());
  EXPECT_EQ(stats.occluded, 0u);  // a single plane hides nothing
  double worst = 0;
  std::vector<uint8_t> observed(cloud.points.size(), 0);
  for (const auto& o : out) {
    ASSERT_LT(o.point_index, cloud.points.size());
    observed[o.point_index] = 1;
    worst = std::max(worst, std::abs(o.temperature_c - cloud.truth_c[o.point_index]));
    EXPECT_GT(o.weight, 0.0f);
    EXPECT_LE(o.weight, 1.0f);
  }
  EXPECT_LT(worst, 0.01) << "distorted " << distorted;
  // Every point well inside the image is observed.
  std::size_t inside = 0, inside_observed = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const auto border = s.border_px(cloud.points[i].cast<double>());
    if (border && *border > 5.0) {
      ++inside;
      inside_observed += observed[i];
    }
  }
  EXPECT_GT(inside, 15000u);
  EXPECT_EQ(inside_observed, inside);
}

TEST(FrameFusion, WallTemperaturesWithinTenMillikelvin) { wall_temperatures(false); }
TEST(FrameFusion, WallTemperaturesWithinTenMillikelvinWithDistortion) { wall_temperatures(true); }

TEST(FrameFusion, WeightsAreTheAnalyticFactors) {
  ViewRig s(true, 35.0, 10.0);  // oblique: incidence 25..55 deg over the frame
  Scene scene;
  s.render(scene);
  const Cloud cloud = cast_points(s, scene, s.T_world_cam.translation(), 20000, 6);
  std::vector<Eigen::Vector3f> normals;
  estimate_normals(cloud.points, 0.25, s.T_world_cam.translation().cast<float>(), normals);
  FusionConfig config = s.config();
  config.max_range_m = 9.5;  // cuts through the frame
  const FrameFusion fusion(s.camera, s.model, s.T_cam_body, config);
  const std::vector<uint8_t> paint(cloud.points.size(), 1);
  std::vector<Observation> out;
  const double rate = 0.6;
  const auto stats = fusion.fuse(s.view(), s.T_world_body, rate, cloud.points, normals, paint, out);
  expect_counts_add_up(stats);
  EXPECT_GT(stats.rejected_weight, 100u);  // the range limit
  EXPECT_GT(stats.observed, 5000u);
  const Eigen::Vector3d c = s.T_world_cam.translation();
  double worst = 0;
  for (const auto& o : out) {
    const Eigen::Vector3d q = cloud.points[o.point_index].cast<double>();
    const double range = (q - c).norm();
    const double incidence_cos = std::abs((c - q).x()) / range;  // wall normal is +-x
    const double border = *s.border_px(q);
    const double x = range / 10.0, b = rate / config.blur_rate_scale_rad_s;
    const double expected =
        incidence_cos * (1.0 / (1.0 + x * x)) *
        std::min(1.0, (border - config.border_margin_px) / (4.0 * config.border_margin_px)) *
        (1.0 / (1.0 + b * b));
    EXPECT_LE(range, 9.5 + 1e-4);
    worst = std::max(worst, std::abs(o.weight - expected) / expected);
  }
  EXPECT_LT(worst, 1e-3);
}

void pillar_occlusion(bool distorted, bool with_normals, bool paint_half, int points = 30000) {
  ViewRig s(distorted, 8.0, 0.0);
  Scene scene;
  scene.wall_x_m = 8.0;
  // A 0.6 m pillar 4 m in front of the camera, on its optical axis, taller than the view.
  const Eigen::Vector3d c = s.T_world_cam.translation();
  const double y_axis = c.y() + std::tan(8.0 * kRadPerDeg) * (4.2 - c.x());
  scene.pillar = Box{{4.0, y_axis - 0.3, -5.0}, {4.4, y_axis + 0.3, 10.0}};
  s.render(scene);
  // The LiDAR sits 15 cm to the camera's right: it sees wall behind the pillar's left edge that the camera
  // cannot.
  const Eigen::Vector3d lidar = c + s.T_world_cam.linear() * Eigen::Vector3d(0.15, 0.05, -0.03);
  const Cloud cloud = cast_points(s, scene, lidar, points, 7);
  std::vector<Eigen::Vector3f> normals;
  if (with_normals) estimate_normals(cloud.points, 0.25, lidar.cast<float>(), normals);
  const FrameFusion fusion(s.camera, s.model, s.T_cam_body, s.config());
  std::vector<uint8_t> paint(cloud.points.size(), 1);
  if (paint_half) {
    for (std::size_t i = 1; i < paint.size(); i += 2) paint[i] = 0;
  }
  std::vector<Observation> out;
  const auto stats = fusion.fuse(s.view(), s.T_world_body, 0.0, cloud.points, normals, paint, out);
  expect_counts_add_up(stats);
  EXPECT_EQ(stats.zbuffer_points > 0, true);
  std::vector<int> observed(cloud.points.size(), -1);
  for (std::size_t k = 0; k < out.size(); ++k) observed[out[k].point_index] = static_cast<int>(k);

  // Grown pillar: a ray that misses it is clearly visible (not at the silhouette).
  Box grown = *scene.pillar;
  grown.lo.array() -= 0.12;
  grown.hi.array() += 0.12;
  std::size_t hidden = 0, leaks = 0, clear = 0, clear_observed = 0, wall_observed = 0;
  double worst_wall = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (cloud.on_pillar[i] || !paint[i]) continue;
    const Eigen::Vector3d q = cloud.points[i].cast<double>();
    const auto border = s.border_px(q);
    if (!border) continue;
    const bool is_hidden = ray_box(q, c - q, *scene.pillar, 1e-9, 1.0).has_value();
    if (is_hidden) {
      ++hidden;
      leaks += observed[i] >= 0;
      continue;
    }
    if (observed[i] >= 0) {
      ++wall_observed;
      worst_wall = std::max(
          worst_wall, std::abs(out[static_cast<std::size_t>(observed[i])].temperature_c - cloud.truth_c[i]));
    }
    if (*border > 25.0 && !ray_box(q, c - q, grown, 1e-9, 1.0)) {
      ++clear;
      clear_observed += observed[i] >= 0;
    }
  }
  SCOPED_TRACE(testing::Message() << "distorted " << distorted << " normals " << with_normals << " half "
                                  << paint_half);
  EXPECT_GT(hidden, static_cast<std::size_t>(points) / 150);  // the parallax exists in this scene
  EXPECT_EQ(leaks, 0u);
  EXPECT_GT(clear, static_cast<std::size_t>(points) / (paint_half ? 15 : 7.5));
  EXPECT_GE(static_cast<double>(clear_observed), 0.99 * static_cast<double>(clear));
  // No painted wall point took pillar pixels (the silhouette is left unpainted rather than mixed).
  EXPECT_LT(worst_wall, 0.02);
  EXPECT_GT(wall_observed, clear_observed / 2);
  // The pillar's face is painted with its temperature (median; its silhouette pixels are mixed).
  std::vector<double> pillar_c;
  for (const auto& o : out) {
    if (cloud.on_pillar[o.point_index]) pillar_c.push_back(o.temperature_c);
  }
  ASSERT_GT(pillar_c.size(), static_cast<std::size_t>(points) / 60);
  // The pillar's own silhouette is not guarded (it is the nearest surface): only its points within a pixel
  // of the edge mix in wall pixels.
  const auto mixed =
      std::count_if(pillar_c.begin(), pillar_c.end(), [](double t) { return std::abs(t - 40.0) > 0.05; });
  EXPECT_LT(static_cast<double>(mixed), 0.01 * static_cast<double>(pillar_c.size()));
  std::nth_element(pillar_c.begin(), pillar_c.begin() + pillar_c.size() / 2, pillar_c.end());
  EXPECT_NEAR(pillar_c[pillar_c.size() / 2], 40.0, 0.01);
  EXPECT_GT(stats.occluded, hidden);  // hidden ones plus the conservative silhouette band
}

TEST(FrameFusion, NoLeakBehindAPillar) { pillar_occlusion(false, false, false); }
TEST(FrameFusion, NoLeakBehindAPillarWithNormals) { pillar_occlusion(false, true, false); }
TEST(FrameFusion, NoLeakBehindAPillarPaintingHalfThePoints) { pillar_occlusion(false, false, true); }
TEST(FrameFusion, NoLeakBehindAPillarWithDistortion) { pillar_occlusion(true, true, false); }
// 1 point per ~60 pixels (a quarter of an Avia scan's density): the dilation still closes the holes.
TEST(FrameFusion, NoLeakBehindAPillarSparsePoints) { pillar_occlusion(false, false, false, 7000); }

// A wall seen obliquely (incidence 50..80 deg) recedes by more than the fixed tolerance across the z-buffer
// window: with its normals the slope term keeps it from hiding itself; without them part of it would be
// lost.
TEST(FrameFusion, ObliqueWallDoesNotOccludeItselfWithNormals) {
  ViewRig s(false, 66.0, 0.0);
  Scene scene;
  s.render(scene);
  const Cloud cloud = cast_points(s, scene, s.T_world_cam.translation(), 30000, 8);
  std::vector<Eigen::Vector3f> normals;
  estimate_normals(cloud.points, 0.25, s.T_world_cam.translation().cast<float>(), normals);
  const FrameFusion fusion(s.camera, s.model, s.T_cam_body, s.config());
  const std::vector<uint8_t> paint(cloud.points.size(), 1);
  std::vector<Observation> with, without;
  const auto stats_with = fusion.fuse(s.view(), s.T_world_body, 0.0, cloud.points, normals, paint, with);
  const auto stats_without = fusion.fuse(s.view(), s.T_world_body, 0.0, cloud.points, {}, paint, without);
  expect_counts_add_up(stats_with);
  expect_counts_add_up(stats_without);
  // Points the camera sees at < 72 deg, well inside the image, with a normal.
  const Eigen::Vector3d c = s.T_world_cam.translation();
  std::vector<uint8_t> observed(cloud.points.size(), 0), observed_without(cloud.points.size(), 0);
  for (const auto& o : with) observed[o.point_index] = 1;
  for (const auto& o : without) observed_without[o.point_index] = 1;
  std::size_t eligible = 0, painted = 0, painted_without = 0;
  double worst = 0;
  for (const auto& o : with)
    worst = std::max(worst, std::abs(o.temperature_c - cloud.truth_c[o.point_index]));
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3d q = cloud.points[i].cast<double>();
    const auto border = s.border_px(q);
    if (!border || *border < 25.0 || normals[i].isZero()) continue;
    if (std::abs((c - q).x()) / (c - q).norm() < std::cos(72.0 * kRadPerDeg)) continue;
    ++eligible;
    painted += observed[i];
    painted_without += observed_without[i];
  }
  ASSERT_GT(eligible, 5000u);
  EXPECT_GE(static_cast<double>(painted), 0.995 * static_cast<double>(eligible));
  EXPECT_LT(static_cast<double>(painted_without), 0.95 * static_cast<double>(eligible));
  EXPECT_LT(stats_with.occluded, stats_without.occluded);
  // 16-22 m away at 66 deg a pixel spans ~4 cm of a 4 degC/m field: the bilinear sample is still exact
  // to ~10 mK.
  EXPECT_LT(worst, 0.02);
}

TEST(FrameFusion, CameraFromBodyMapsImuPointsLikeTheLidarPath) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> x(-1.0, 1.0);
  for (int k = 0; k < 20; ++k) {
    Eigen::Isometry3d T_cam_lidar = Eigen::Isometry3d::Identity(),
                      T_imu_lidar = Eigen::Isometry3d::Identity();
    T_cam_lidar.linear() = Eigen::Quaterniond(x(rng), x(rng), x(rng), x(rng)).normalized().toRotationMatrix();
    T_cam_lidar.translation() = Eigen::Vector3d(x(rng), x(rng), x(rng)) * 0.2;
    T_imu_lidar.linear() = Eigen::Quaterniond(x(rng), x(rng), x(rng), x(rng)).normalized().toRotationMatrix();
    T_imu_lidar.translation() = Eigen::Vector3d(x(rng), x(rng), x(rng)) * 0.1;
    const Eigen::Vector3d p_lidar(x(rng) * 10, x(rng) * 10, x(rng) * 10);
    const Eigen::Vector3d p_cam = T_cam_lidar * p_lidar, p_imu = T_imu_lidar * p_lidar;
    EXPECT_LT((camera_from_body(T_cam_lidar, T_imu_lidar) * p_imu - p_cam).norm(), 1e-12);
  }
}

TEST(FrameFusion, OutOfRangeDnIsRejectedAndCounted) {
  ViewRig s(false, 0.0, 0.0);
  s.dn.assign(640 * 512, 0);  // DN 0: below the radiance of -100 degC with this offset
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 100; ++i) points.emplace_back(5.0f, -0.2f + 0.004f * i, 1.6f);
  const std::vector<uint8_t> paint(points.size(), 1);
  const FrameFusion fusion(s.camera, s.model, s.T_cam_body, s.config());
  std::vector<Observation> out;
  const auto stats = fusion.fuse(s.view(), s.T_world_body, 0.0, points, {}, paint, out);
  expect_counts_add_up(stats);
  EXPECT_EQ(stats.rejected_radiometry, 100u);
  EXPECT_TRUE(out.empty());
}

// At the edge of the radiometric model's range the fusion takes exactly the DN the model accepts.
TEST(FrameFusion, RadiometricRangeEdgeFollowsTheModel) {
  ViewRig s(false, 0.0, 0.0);
  const auto accepts = [&](int dn) {
    try {
      s.model.object_temperature_from_dn(dn, kEmissivity, kReflectedC);
      return true;
    } catch (const std::out_of_range&) {
      return false;
    }
  };
  int lo = 0, hi = 20000;  // accepts(hi), not accepts(lo)
  ASSERT_TRUE(accepts(hi) && !accepts(lo));
  while (hi - lo > 1) (accepts((lo + hi) / 2) ? hi : lo) = (lo + hi) / 2;
  const Eigen::Vector3d c = s.T_world_cam.translation();
  const std::vector<Eigen::Vector3f> points{(c + Eigen::Vector3d(5, 0, 0)).cast<float>()};
  const std::vector<uint8_t> paint{1};
  const FrameFusion fusion(s.camera, s.model, s.T_cam_body, s.config());
  for (int dn = lo - 2; dn <= hi + 2; ++dn) {
    s.dn.assign(640 * 512, static_cast<uint16_t>(dn));
    std::vector<Observation> out;
    const auto stats = fusion.fuse(s.view(), s.T_world_body, 0.0, points, {}, paint, out);
    expect_counts_add_up(stats);
    EXPECT_EQ(stats.observed, accepts(dn) ? 1u : 0u) << dn;
    EXPECT_EQ(stats.rejected_radiometry, accepts(dn) ? 0u : 1u) << dn;
    if (!out.empty()) {
      EXPECT_NEAR(out[0].temperature_c, s.model.object_temperature_from_dn(dn, kEmissivity, kReflectedC),
                  1e-4);
    }
  }
}

TEST(FrameFusion, BehindNonFiniteAndOutsideAreCounted) {
  ViewRig s(false, 0.0, 0.0);
  s.dn.assign(640 * 512, 12000);
  const Eigen::Vector3d c = s.T_world_cam.translation();
  std::vector<Eigen::Vector3f> points{
      (c + Eigen::Vector3d(5, 0, 0)).cast<float>(),    // ahead: observed
      (c + Eigen::Vector3d(-5, 0, 0)).cast<float>(),   // behind
      (c + Eigen::Vector3d(5, 20, 0)).cast<float>(),   // far off the image
      Eigen::Vector3f(std::nanf(""), 0, 0),            // not finite
      (c + Eigen::Vector3d(5, 0.1, 0)).cast<float>(),  // not painted
  };
  const std::vector<uint8_t> paint{1, 1, 1, 1, 0};
  const FrameFusion fusion(s.camera, s.model, s.T_cam_body, s.config());
  std::vector<Observation> out{{99, 1.0f, 1.0f}};  // fuse() appends
  const auto stats = fusion.fuse(s.view(), s.T_world_body, 0.0, points, {}, paint, out);
  expect_counts_add_up(stats);
  EXPECT_EQ(stats.candidates, 4u);
  EXPECT_EQ(stats.behind_or_outside, 3u);
  EXPECT_EQ(stats.observed, 1u);
  EXPECT_EQ(stats.zbuffer_points, 2u);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].point_index, 99u);
  EXPECT_EQ(out[1].point_index, 0u);
  EXPECT_NEAR(out[1].temperature_c, s.model.object_temperature_from_dn(12000, kEmissivity, kReflectedC),
              1e-4);
}

TEST(FrameFusion, RejectsBadInput) {
  ViewRig s(false, 0.0, 0.0);
  s.dn.assign(640 * 512, 12000);
  FusionConfig bad = s.config();
  bad.zbuffer_cell_px = 0;
  EXPECT_THROW(FrameFusion(s.camera, s.model, s.T_cam_body, bad), std::invalid_argument);
  Eigen::Isometry3d sheared = s.T_cam_body;
  sheared.linear()(0, 1) += 0.1;
  EXPECT_THROW(FrameFusion(s.camera, s.model, sheared, s.config()), std::invalid_argument);
  bad = s.config();
  bad.emissivity = 0.9;
  bad.reflected_temperature_c = 299.9;
  EXPECT_NO_THROW(FrameFusion(s.camera, s.model, s.T_cam_body, bad));

  const FrameFusion fusion(s.camera, s.model, s.T_cam_body, s.config());
  std::vector<Eigen::Vector3f> points(10, Eigen::Vector3f(5, 0, 1.6f));
  std::vector<uint8_t> paint(10, 1);
  std::vector<Eigen::Vector3f> normals(3, Eigen::Vector3f::UnitX());
  std::vector<Observation> out;
  ThermalImageView view = s.view();
  EXPECT_THROW(fusion.fuse(view, s.T_world_body, 0, points, normals, paint, out), std::invalid_argument);
  std::vector<uint8_t> short_paint(9, 1);
  EXPECT_THROW(fusion.fuse(view, s.T_world_body, 0, points, {}, short_paint, out), std::invalid_argument);
  ThermalImageView small = view;
  small.width_px = 320;
  EXPECT_THROW(fusion.fuse(small, s.T_world_body, 0, points, {}, paint, out), std::invalid_argument);
  ThermalImageView empty = view;
  empty.dn = nullptr;
  EXPECT_THROW(fusion.fuse(empty, s.T_world_body, 0, points, {}, paint, out), std::invalid_argument);
  Eigen::Isometry3d nan_pose = s.T_world_body;
  nan_pose.translation().x() = std::nan("");
  EXPECT_THROW(fusion.fuse(view, nan_pose, 0, points, {}, paint, out), std::invalid_argument);
  EXPECT_TRUE(out.empty());
  EXPECT_NO_THROW(fusion.fuse(view, s.T_world_body, std::nan(""), points, {}, paint, out));
  EXPECT_TRUE(out.empty());  // blur weight of a non-finite rate is 0
}

}  // namespace
}  // namespace thermolio::fusion
