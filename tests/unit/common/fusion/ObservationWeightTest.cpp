// Observation weights: each factor rejects exactly at its configured limit, falls monotonically, has the
// documented value at its reference points, and the weight is their product.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/fusion/ObservationWeight.hpp"

namespace thermolio::fusion {
namespace {

double cos_deg(double deg) { return std::cos(deg * std::numbers::pi / 180.0); }

ObservationGeometry good() { return {1.0, 5.0, 100.0, 0.0}; }

TEST(ObservationWeight, IncidenceRejectsBeyondTheLimitAndWeighsCosine) {
  const FusionConfig c;  // 75 deg
  auto g = good();
  g.incidence_cos = cos_deg(74.9);
  const double at_limit = observation_weight(c, g);
  EXPECT_GT(at_limit, 0.0);
  g.incidence_cos = cos_deg(75.1);
  EXPECT_EQ(observation_weight(c, g), 0.0);
  const ObservationWeights w(c);
  // A normal pointing away from the camera counts as its mirror (the sign is only a convention).
  EXPECT_NEAR(w.incidence(cos_deg(30)), cos_deg(30), 1e-15);
  EXPECT_NEAR(w.incidence(-cos_deg(30)), cos_deg(30), 1e-15);
  double previous = 2.0;
  for (double deg = 0; deg < 75; deg += 0.5) {
    const double value = w.incidence(cos_deg(deg));
    EXPECT_LT(value, previous) << deg;
    previous = value;
  }
  FusionConfig wide;
  wide.max_incidence_deg = 90.0;
  EXPECT_GT(ObservationWeights(wide).incidence(cos_deg(89.9)), 0.0);
  EXPECT_EQ(ObservationWeights(wide).incidence(0.0), 0.0);
}

TEST(ObservationWeight, RangeLimitsAndFalloff) {
  const FusionConfig c;  // 0.5 .. 60 m
  const ObservationWeights w(c);
  EXPECT_EQ(w.range(0.49), 0.0);
  EXPECT_GT(w.range(0.51), 0.0);
  EXPECT_GT(w.range(59.9), 0.0);
  EXPECT_EQ(w.range(60.1), 0.0);
  EXPECT_NEAR(w.range(kRangeWeightScaleM), 0.5, 1e-12);
  EXPECT_NEAR(w.range(20.0), 1.0 / 5.0, 1e-12);
  double previous = 2.0;
  for (double r = 0.5; r <= 60; r += 0.25) {
    EXPECT_LT(w.range(r), previous) << r;
    previous = w.range(r);
  }
}

TEST(ObservationWeight, BorderMarginAndRamp) {
  const FusionConfig c;  // 4 px, ramp over 16 px
  const ObservationWeights w(c);
  EXPECT_EQ(w.border(-1.0), 0.0);
  EXPECT_EQ(w.border(3.9), 0.0);
  EXPECT_EQ(w.border(4.0), 0.0);
  EXPECT_GT(w.border(4.1), 0.0);
  EXPECT_NEAR(w.border(12.0), 0.5, 1e-12);
  EXPECT_EQ(w.border(20.0), 1.0);
  EXPECT_EQ(w.border(300.0), 1.0);
  double previous = 0.0;
  for (double d = 4.5; d <= 20; d += 0.5) {
    EXPECT_GT(w.border(d), previous) << d;
    previous = w.border(d);
  }
  FusionConfig none;
  none.border_margin_px = 0.0;
  EXPECT_EQ(ObservationWeights(none).border(0.0), 1.0);
  EXPECT_EQ(ObservationWeights(none).border(-0.1), 0.0);
}

TEST(ObservationWeight, MotionBlur) {
  FusionConfig c;
  c.blur_rate_scale_rad_s = 2.0;
  const ObservationWeights w(c);
  EXPECT_EQ(w.blur(0.0), 1.0);
  EXPECT_NEAR(w.blur(2.0), 0.5, 1e-12);
  EXPECT_NEAR(w.blur(-2.0), 0.5, 1e-12);
  EXPECT_NEAR(w.blur(6.0), 0.1, 1e-12);
  double previous = 2.0;
  for (double r = 0; r <= 10; r += 0.1) {
    EXPECT_LT(w.blur(r), previous);
    previous = w.blur(r);
  }
}

TEST(ObservationWeight, ProductOfFactorsAndNonFiniteRejects) {
  const FusionConfig c;
  const ObservationGeometry g{cos_deg(40), 12.0, 10.0, 0.7};
  const double expected = cos_deg(40) * (1.0 / (1.0 + 1.44)) * ((10.0 - 4.0) / 16.0) * (1.0 / (1.0 + 0.49));
  EXPECT_NEAR(observation_weight(c, g), expected, 1e-12);
  for (int field = 0; field < 4; ++field) {
    auto bad = g;
    double* values[] = {&bad.incidence_cos, &bad.range_m, &bad.border_distance_px, &bad.angular_rate_rad_s};
    *values[field] = std::nan("");
    EXPECT_EQ(observation_weight(c, bad), 0.0) << field;
  }
  EXPECT_EQ(observation_weight(c, good()), 1.0 / (1.0 + 0.25));
}

}  // namespace
}  // namespace thermolio::fusion
