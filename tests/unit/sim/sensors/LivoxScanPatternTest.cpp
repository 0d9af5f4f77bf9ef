// The modelled Livox scan: every ray inside the FoV, exact point rates, coverage that fills in with
// integration time, and the same rays every run. Coverage is the fraction of 1 x 1 deg cells (in the
// pattern's own angular coordinates) with their centre inside the FoV that at least one ray falls in; the
// figures reached are printed so a change in the pattern shows before a bound fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/sensors/LivoxScanPattern.hpp"

namespace thermolio::sim {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// The ray in the two angles the pattern is defined in, in degrees: for a circular FoV the off-axis angle
// projected onto y and z, for a rectangular one azimuth and elevation.
struct AngularPosition {
  double horizontal_deg;
  double vertical_deg;
};

AngularPosition angular_position(const LivoxScanPatternConfig& config, const Eigen::Vector3d& ray) {
  if (config.fov_shape == LivoxFovShape::kCircular) {
    const double off_axis_deg = std::acos(std::clamp(ray.x(), -1.0, 1.0)) * kRadToDeg;
    const double around_rad = std::atan2(ray.z(), ray.y());
    return {off_axis_deg * std::cos(around_rad), off_axis_deg * std::sin(around_rad)};
  }
  return {std::atan2(ray.y(), ray.x()) * kRadToDeg, std::asin(std::clamp(ray.z(), -1.0, 1.0)) * kRadToDeg};
}

class CoverageGrid {
 public:
  explicit CoverageGrid(const LivoxScanPatternConfig& config)
      : half_h_deg_(0.5 * config.fov_horizontal_deg), half_v_deg_(0.5 * config.fov_vertical_deg) {
    cells_h_ = 2 * static_cast<int>(std::ceil(half_h_deg_));
    cells_v_ = 2 * static_cast<int>(std::ceil(half_v_deg_));
    hit_.assign(static_cast<std::size_t>(cells_h_ * cells_v_), false);
  }

  void add(const AngularPosition& p) {
    const int i = static_cast<int>(std::floor(p.horizontal_deg + cells_h_ / 2));
    const int j = static_cast<int>(std::floor(p.vertical_deg + cells_v_ / 2));
    if (i >= 0 && i < cells_h_ && j >= 0 && j < cells_v_)
      hit_[static_cast<std::size_t>(j * cells_h_ + i)] = true;
  }

  // Fraction of the cells whose centre lies in the ellipse (circle) the pattern is built to fill.
  double inscribed_coverage() const { return coverage(true); }
  // Fraction of the whole box (only meaningful for a rectangular FoV).
  double box_coverage() const { return coverage(false); }

 private:
  double coverage(bool inscribed_only) const {
    int inside = 0;
    int hit = 0;
    for (int j = 0; j < cells_v_; ++j) {
      for (int i = 0; i < cells_h_; ++i) {
        const double h = (i + 0.5 - cells_h_ / 2) / half_h_deg_;
        const double v = (j + 0.5 - cells_v_ / 2) / half_v_deg_;
        const bool in_box = std::abs(h) <= 1.0 && std::abs(v) <= 1.0;
        const bool in_ellipse = h * h + v * v <= 1.0;
        if (!(inscribed_only ? in_ellipse : in_box)) continue;
        ++inside;
        if (hit_[static_cast<std::size_t>(j * cells_h_ + i)]) ++hit;
      }
    }
    return static_cast<double>(hit) / inside;
  }

  double half_h_deg_;
  double half_v_deg_;
  int cells_h_ = 0;
  int cells_v_ = 0;
  std::vector<bool> hit_;
};

struct PatternCase {
  const char* name;
  LivoxScanPatternConfig config;
};

std::vector<PatternCase> pattern_cases() {
  return {{"Mid70", LivoxScanPatternConfig{}}, {"Avia", avia_scan_pattern_config()}};
}

class LivoxScanPatternCases : public ::testing::TestWithParam<PatternCase> {};

TEST_P(LivoxScanPatternCases, EveryRayIsUnitAndInsideTheFov) {
  const LivoxScanPattern pattern(GetParam().config);
  const LivoxScanPatternConfig& c = pattern.config();
  const double tolerance_deg = 1e-9;
  const std::uint64_t points = pattern.points_in(1.0);
  for (std::uint64_t n = 0; n < points; ++n) {
    const Eigen::Vector3d ray = pattern.ray_direction(n);
    ASSERT_NEAR(ray.norm(), 1.0, 1e-12) << "point " << n;
    ASSERT_GT(ray.x(), 0.0) << "point " << n;
    if (c.fov_shape == LivoxFovShape::kCircular) {
      const double off_axis_deg = std::acos(std::clamp(ray.x(), -1.0, 1.0)) * kRadToDeg;
      ASSERT_LE(off_axis_deg, 0.5 * c.fov_horizontal_deg + tolerance_deg) << "point " << n;
    } else {
      const AngularPosition p = angular_position(c, ray);
      ASSERT_LE(std::abs(p.horizontal_deg), 0.5 * c.fov_horizontal_deg + tolerance_deg) << "point " << n;
      ASSERT_LE(std::abs(p.vertical_deg), 0.5 * c.fov_vertical_deg + tolerance_deg) << "point " << n;
    }
  }
}

TEST_P(LivoxScanPatternCases, StaysInsideTheFovAfterAnHour) {
  // Phases are reduced per revolution, so a point an hour in is as precise as one at the start.
  const LivoxScanPattern pattern(GetParam().config);
  const LivoxScanPatternConfig& c = pattern.config();
  const std::uint64_t first = pattern.points_in(3600.0);
  for (std::uint64_t n = first; n < first + 10'000; ++n) {
    const Eigen::Vector3d ray = pattern.ray_direction(n);
    ASSERT_NEAR(ray.norm(), 1.0, 1e-12) << "point " << n;
    const AngularPosition p = angular_position(c, ray);
    ASSERT_LE(std::abs(p.horizontal_deg), 0.5 * c.fov_horizontal_deg + 1e-9) << "point " << n;
    ASSERT_LE(std::abs(p.vertical_deg), 0.5 * c.fov_vertical_deg + 1e-9) << "point " << n;
  }
}

TEST_P(LivoxScanPatternCases, ReachesTheEdgeOfTheFov) {
  // A pattern that stayed well inside would pass the FoV test and still be wrong.
  const LivoxScanPattern pattern(GetParam().config);
  const LivoxScanPatternConfig& c = pattern.config();
  double max_h_deg = 0.0;
  double max_v_deg = 0.0;
  for (std::uint64_t n = 0; n < pattern.points_in(1.0); ++n) {
    const AngularPosition p = angular_position(c, pattern.ray_direction(n));
    max_h_deg = std::max(max_h_deg, std::abs(p.horizontal_deg));
    max_v_deg = std::max(max_v_deg, std::abs(p.vertical_deg));
  }
  EXPECT_GT(max_h_deg, 0.5 * c.fov_horizontal_deg - 0.5);
  EXPECT_GT(max_v_deg, 0.5 * c.fov_vertical_deg - 0.5);
}

TEST_P(LivoxScanPatternCases, CoverageGrowsWithIntegrationTime) {
  const LivoxScanPattern pattern(GetParam().config);
  CoverageGrid grid(pattern.config());
  std::uint64_t n = 0;
  double previous = 0.0;
  for (const double t_s : {0.01, 0.05, 0.1, 0.2, 0.5, 1.0}) {
    for (; n < pattern.points_in(t_s); ++n)
      grid.add(angular_position(pattern.config(), pattern.ray_direction(n)));
    const double coverage = grid.inscribed_coverage();
    std::cout << "  " << GetParam().name << " coverage after " << t_s << " s: " << 100.0 * coverage
              << " % of the inscribed FoV";
    if (pattern.config().fov_shape == LivoxFovShape::kRectangular) {
      std::cout << ", " << 100.0 * grid.box_coverage() << " % of the 70.4 x 77.2 deg box";
    }
    std::cout << "\n";
    ::testing::Test::RecordProperty(std::string("coverage_pct_") + std::to_string(t_s),
                                    std::to_string(100.0 * coverage));
    EXPECT_GE(coverage, previous);
    if (t_s == 0.1) {
      EXPECT_GT(coverage, 0.50);
    }
    if (t_s == 1.0) {
      EXPECT_GT(coverage, 0.90);
    }
    previous = coverage;
  }
}

TEST_P(LivoxScanPatternCases, IsDeterministic) {
  const LivoxScanPattern a(GetParam().config);
  const LivoxScanPattern b(GetParam().config);
  for (std::uint64_t n = 0; n < 100'000; n += 997) EXPECT_EQ(a.ray_direction(n), b.ray_direction(n));
  // And stateless: the ray of a point does not depend on which points were asked for before.
  const Eigen::Vector3d late = a.ray_direction(5'000'000);
  EXPECT_EQ(LivoxScanPattern(GetParam().config).ray_direction(5'000'000), late);
}

INSTANTIATE_TEST_SUITE_P(Models, LivoxScanPatternCases, ::testing::ValuesIn(pattern_cases()),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(LivoxScanPattern, Mid70RateIsExact) {
  const LivoxScanPattern mid70;
  EXPECT_EQ(mid70.config().point_rate_hz, 100'000.0);
  EXPECT_DOUBLE_EQ(mid70.point_interval_s(), 10e-6);
  EXPECT_EQ(mid70.time_of_point_s(100'000), 1.0);
  EXPECT_EQ(mid70.time_of_point_s(360'000'000), 3600.0);  // no drift after an hour
  EXPECT_DOUBLE_EQ(mid70.time_of_point_s(1), 10e-6);
  EXPECT_EQ(mid70.points_in(1.0), 100'000u);
  EXPECT_EQ(mid70.points_in(0.1), 10'000u);
}

TEST(LivoxScanPattern, AviaRateIsExact) {
  const LivoxScanPattern avia(avia_scan_pattern_config());
  EXPECT_EQ(avia.config().point_rate_hz, 240'000.0);
  EXPECT_DOUBLE_EQ(avia.point_interval_s(), 1.0 / 240'000.0);
  EXPECT_EQ(avia.time_of_point_s(240'000), 1.0);
  EXPECT_EQ(avia.time_of_point_s(864'000'000), 3600.0);
  EXPECT_EQ(avia.points_in(1.0), 240'000u);
  EXPECT_EQ(avia.points_in(0.1), 24'000u);
}

TEST(LivoxScanPattern, RayAtAPointTimeIsThePointRay) {
  const LivoxScanPattern mid70;
  EXPECT_EQ(mid70.ray_direction(12'345), mid70.ray_direction_at(mid70.time_of_point_s(12'345)));
}

TEST(LivoxScanPattern, RejectsBadConfigAndInput) {
  LivoxScanPatternConfig bad_rate;
  bad_rate.point_rate_hz = 0.0;
  EXPECT_THROW(LivoxScanPattern{bad_rate}, std::invalid_argument);
  LivoxScanPatternConfig equal_prisms;
  equal_prisms.prism2_rate_hz = equal_prisms.prism1_rate_hz;
  EXPECT_THROW(LivoxScanPattern{equal_prisms}, std::invalid_argument);
  LivoxScanPatternConfig wide;
  wide.fov_horizontal_deg = wide.fov_vertical_deg = 200.0;
  EXPECT_THROW(LivoxScanPattern{wide}, std::invalid_argument);
  LivoxScanPatternConfig oval_circle;
  oval_circle.fov_vertical_deg = 60.0;
  EXPECT_THROW(LivoxScanPattern{oval_circle}, std::invalid_argument);
  const LivoxScanPattern mid70;
  EXPECT_THROW(mid70.ray_direction_at(-1.0), std::invalid_argument);
  EXPECT_THROW(mid70.points_in(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::sim
