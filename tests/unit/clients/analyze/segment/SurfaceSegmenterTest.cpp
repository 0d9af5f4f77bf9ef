// SurfaceSegmenter on synthetic maps: surfaces sampled on a 2 cm grid with 5 mm of noise across them (a
// real map's surfaces are 1-2 cm thick), each voxel knowing the class it was made for.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <vector>

#include "clients/analyze/segment/SurfaceSegmenter.hpp"

namespace thermolio::analyze::segment {
namespace {

constexpr float kVoxelM = 0.02f;
constexpr double kGroundZ = -1.6;  // the rig starts 1.6 m above the ground, as a session's map does

struct SyntheticMap {
  std::vector<fusion::VoxelRecord> voxels;
  std::vector<SurfaceClass> truth;
  std::mt19937 rng{7};

  // A rectangle from `corner` spanned by `a` and `b` (metres), normal n = a x b normalised, at
  // `temperature_c(point)`.
  void rectangle(const Eigen::Vector3d& corner, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 SurfaceClass c, const std::function<double(const Eigen::Vector3d&)>& temperature_c) {
    std::normal_distribution<double> across(0.0, 0.005), noise_c(0.0, 0.05);
    const Eigen::Vector3d n = a.cross(b).normalized();
    const int na = static_cast<int>(std::ceil(a.norm() / kVoxelM)), nb = static_cast<int>(std::ceil(b.norm() / kVoxelM));
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j) {
        const Eigen::Vector3d p = corner + a * ((i + 0.5) / na) + b * ((j + 0.5) / nb) + n * across(rng);
        fusion::VoxelRecord v;
        v.position_m = p.cast<float>();
        v.temperature_c = static_cast<float>(temperature_c(p) + noise_c(rng));
        v.temperature_min_c = v.temperature_max_c = v.temperature_c;
        v.observations = 3;
        v.voxel_size_m = kVoxelM;
        voxels.push_back(v);
        truth.push_back(c);
      }
  }
  void rectangle(const Eigen::Vector3d& corner, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 SurfaceClass c, double temperature_c) {
    rectangle(corner, a, b, c, [temperature_c](const Eigen::Vector3d&) { return temperature_c; });
  }
};

// Intersection over union of class c between the segmentation and the truth.
double iou(const SyntheticMap& map, const Segmentation& s, SurfaceClass c) {
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < map.voxels.size(); ++i) {
    const bool p = s.class_of_voxel(i) == c, t = map.truth[i] == c;
    both += p && t;
    either += p || t;
  }
  return either ? double(both) / double(either) : 0.0;
}

// A 10 m x 10 m floor and, along x = 5 facing -x, a 12 m x 4 m brick wall at 30 degC with a 2 m x 1.5 m
// window 3.5 degC colder (glass under a clear night sky).
SyntheticMap floor_and_wall() {
  SyntheticMap m;
  m.rectangle({-5, -6, kGroundZ}, {10, 0, 0}, {0, 12, 0}, SurfaceClass::kGround, 28.0);
  const double y0 = 1.0, y1 = 3.0, z0 = kGroundZ + 1.2, z1 = kGroundZ + 2.7;
  const auto in_window = [&](const Eigen::Vector3d& p) { return p.y() > y0 && p.y() < y1 && p.z() > z0 && p.z() < z1; };
  m.rectangle({5, -6, kGroundZ + 0.02}, {0, 12, 0}, {0, 0, 4}, SurfaceClass::kWall,
              [&](const Eigen::Vector3d& p) { return in_window(p) ? 26.5 : 30.0; });
  for (std::size_t i = 0; i < m.voxels.size(); ++i)
    if (m.truth[i] == SurfaceClass::kWall && in_window(m.voxels[i].position_m.cast<double>()))
      m.truth[i] = SurfaceClass::kWindow;
  return m;
}

TEST(SurfaceSegmenter, FindsTheGroundBelowTheOriginTheWallAndItsColderWindow) {
  const SyntheticMap m = floor_and_wall();
  const Segmentation s = SurfaceSegmenter().segment(m.voxels);
  ASSERT_TRUE(s.ground_found);
  EXPECT_NEAR(-s.ground_offset_m / s.ground_normal.z(), kGroundZ, 0.01);
  EXPECT_GT(iou(m, s, SurfaceClass::kGround), 0.95);
  EXPECT_GT(iou(m, s, SurfaceClass::kWall), 0.9);
  EXPECT_GT(iou(m, s, SurfaceClass::kWindow), 0.85);
  std::size_t windows = 0;
  for (const SegmentedComponent& c : s.components) {
    if (c.surface_class != SurfaceClass::kWindow) continue;
    ++windows;
    EXPECT_NEAR(c.area_m2, 3.0, 0.4);
    EXPECT_NEAR(c.temperature.mean_c, 26.5, 0.3);
    EXPECT_NEAR(c.min_m.x(), 5.0, 0.03);
    EXPECT_NEAR(c.min_m.y(), 1.0, 0.1);
    EXPECT_NEAR(c.max_m.z(), kGroundZ + 2.7, 0.1);
  }
  EXPECT_EQ(windows, 1u);
}

TEST(SurfaceSegmenter, AWarmerOrRoundPatchIsNoWindow) {
  // A damp patch (round, 1.5 degC colder) and a warm rectangle stay wall.
  SyntheticMap m;
  m.rectangle({-5, -6, kGroundZ}, {10, 0, 0}, {0, 12, 0}, SurfaceClass::kGround, 28.0);
  m.rectangle({5, -6, kGroundZ + 0.02}, {0, 12, 0}, {0, 0, 4}, SurfaceClass::kWall, [](const Eigen::Vector3d& p) {
    const double damp = std::hypot(p.y() + 3.0, p.z() - (kGroundZ + 1.0)) < 0.6 ? -1.5 : 0.0;
    const double warm = p.y() > 1 && p.y() < 3 && p.z() > kGroundZ + 1.5 && p.z() < kGroundZ + 3 ? 3.0 : 0.0;
    return 30.0 + damp + warm;
  });
  const Segmentation s = SurfaceSegmenter().segment(m.voxels);
  for (const SegmentedComponent& c : s.components) EXPECT_NE(c.surface_class, SurfaceClass::kWindow);
  EXPECT_GT(iou(m, s, SurfaceClass::kWall), 0.95);
}

// Four steps (rise 0.15 m, tread 0.35 m, 3 m wide) rising towards +x up to a landing; a 1:12 ramp elsewhere.
SyntheticMap steps_and_ramp() {
  SyntheticMap m;
  const double rise = 0.15, tread = 0.35, width = 3.0;
  // Ground around both, leaving their footprints out.
  m.rectangle({-6, -6, kGroundZ}, {4, 0, 0}, {0, 12, 0}, SurfaceClass::kGround, 28.0);
  m.rectangle({-2, -6, kGroundZ}, {7, 0, 0}, {0, 4.5, 0}, SurfaceClass::kGround, 28.0);
  m.rectangle({-2, 1.5, kGroundZ}, {7, 0, 0}, {0, 4.5, 0}, SurfaceClass::kGround, 28.0);
  for (int k = 0; k < 4; ++k) {
    const double x = -2 + k * tread, z = kGroundZ + (k + 1) * rise;
    m.rectangle({x, -1.5, z - rise + 0.01}, {0, width, 0}, {0, 0, rise - 0.01}, SurfaceClass::kStair, 29.0);
    if (k < 3) m.rectangle({x + 0.01, -1.5, z}, {tread - 0.01, 0, 0}, {0, width, 0}, SurfaceClass::kStair, 29.0);
  }
  m.rectangle({-2 + 3 * tread + 0.01, -1.5, kGroundZ + 0.6}, {1.5, 0, 0}, {0, width, 0}, SurfaceClass::kStair, 29.0);
  // The ramp: 6 m long, from the ground at x = 5 up towards -x to 0.5 m, 1.5 m wide (y 0 .. 1.5).
  const double length = 6.0;
  m.rectangle({5 - length, 0.0, kGroundZ + length / 12.0}, {length, 0, -length / 12.0}, {0, 1.5, 0}, SurfaceClass::kRamp,
              29.5);
  return m;
}

TEST(SurfaceSegmenter, TellsAFlightOfStepsWithItsLandingFromARamp) {
  SyntheticMap m = steps_and_ramp();
  const Segmentation s = SurfaceSegmenter().segment(m.voxels);
  EXPECT_GT(iou(m, s, SurfaceClass::kStair), 0.8);
  EXPECT_GT(iou(m, s, SurfaceClass::kRamp), 0.8);
  EXPECT_GT(iou(m, s, SurfaceClass::kGround), 0.9);
}

TEST(SurfaceSegmenter, ComponentStatisticsAreThoseOfItsVoxels) {
  SyntheticMap m;
  m.rectangle({0, 0, kGroundZ}, {4, 0, 0}, {0, 4, 0}, SurfaceClass::kGround,
              [](const Eigen::Vector3d& p) { return 20.0 + p.x(); });  // 20 .. 24 degC from x = 0 to 4
  const Segmentation s = SurfaceSegmenter().segment(m.voxels);
  ASSERT_EQ(s.components.size(), 1u);
  const SegmentedComponent& c = s.components[0];
  EXPECT_EQ(c.surface_class, SurfaceClass::kGround);
  EXPECT_EQ(c.voxels, m.voxels.size());
  EXPECT_NEAR(c.area_m2, 16.0, 0.3);
  EXPECT_NEAR(c.temperature.mean_c, 22.0, 0.02);
  EXPECT_NEAR(c.temperature.p5_c, 20.2, 0.05);
  EXPECT_NEAR(c.temperature.p95_c, 23.8, 0.05);
  EXPECT_GT(c.temperature.hottest_m.x(), 3.9);
  EXPECT_LT(c.temperature.coldest_m.x(), 0.1);
  EXPECT_NEAR(c.min_m.x(), 0.0, 0.02);
  EXPECT_NEAR(c.max_m.y(), 4.0, 0.02);
}

TEST(SurfaceSegmenter, EmptyAndNonFiniteInputsGiveNoComponents) {
  EXPECT_TRUE(SurfaceSegmenter().segment({}).components.empty());
  fusion::VoxelRecord v;
  v.position_m = Eigen::Vector3f(NAN, 0, 0);
  const std::vector<fusion::VoxelRecord> one{v};
  const Segmentation s = SurfaceSegmenter().segment(one);
  EXPECT_TRUE(s.components.empty());
  EXPECT_EQ(s.voxel_component[0], Segmentation::kNoComponent);
}

TEST(SurfaceSegmenter, RefusesContradictoryRanges) {
  SegmenterConfig c;
  c.step_min_rise_m = 0.3;
  c.step_max_rise_m = 0.2;
  EXPECT_THROW(SurfaceSegmenter(c).segment({}), std::invalid_argument);
}

TEST(SurfaceClassNames, RoundTrip) {
  for (std::size_t k = 0; k < kSurfaceClassCount; ++k) {
    const auto c = static_cast<SurfaceClass>(k);
    EXPECT_EQ(parse_surface_class(surface_class_name(c)), c);
  }
  EXPECT_FALSE(parse_surface_class("windows").has_value());
}

}  // namespace
}  // namespace thermolio::analyze::segment
