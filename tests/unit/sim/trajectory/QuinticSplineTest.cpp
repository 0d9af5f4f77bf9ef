#include <gtest/gtest.h>

#include <random>

#include "sim/trajectory/BandLimitedNoise.hpp"
#include "sim/trajectory/Jet.hpp"
#include "sim/trajectory/QuinticSpline.hpp"

namespace thermolio::sim {
namespace {

TEST(QuinticSpline, MeetsKnotValuesAndDerivatives) {
  const QuinticSpline s({{0.0, 1.0, 0.5, -0.2}, {2.0, 3.0, -1.0, 0.7}, {2.5, -1.0, 0.0, 0.0}});
  for (const SplineKnot& k : s.knots()) {
    // Approach each knot from inside its pieces.
    for (double side : {-1e-9, 1e-9}) {
      const double t = k.t_s + side;
      if (t < 0 || t > 2.5) continue;
      const Jet j = s.at(t).jet;
      EXPECT_NEAR(j.v, k.value, 1e-7);
      EXPECT_NEAR(j.d1, k.d1, 1e-6);
      EXPECT_NEAR(j.d2, k.d2, 1e-5);
    }
  }
  // Outside: the end values, at rest.
  EXPECT_EQ(s.at(-1).jet.v, 1.0);
  EXPECT_EQ(s.at(9).jet.v, -1.0);
  EXPECT_EQ(s.at(9).jet.d1, 0.0);
}

TEST(QuinticSpline, DerivativesMatchFiniteDifferences) {
  const QuinticSpline s({{0.0, 0.0, 0.0, 0.0}, {1.3, 2.0, 1.5, -0.5}, {4.0, 1.0, 0.0, 0.0}});
  const double h = 1e-5;
  for (double t = 0.05; t < 4.0; t += 0.137) {
    const SplineValue c = s.at(t), p = s.at(t + h), m = s.at(t - h);
    EXPECT_NEAR(c.jet.d1, (p.jet.v - m.jet.v) / (2 * h), 1e-6);
    EXPECT_NEAR(c.jet.d2, (p.jet.d1 - m.jet.d1) / (2 * h), 1e-5);
    EXPECT_NEAR(c.jet.d3, (p.jet.d2 - m.jet.d2) / (2 * h), 1e-4);
    EXPECT_NEAR(c.d4, (p.jet.d3 - m.jet.d3) / (2 * h), 1e-3);
  }
  EXPECT_THROW(QuinticSpline({{0, 0, 0, 0}, {0, 1, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(QuinticSpline(std::vector<SplineKnot>{}), std::invalid_argument);
}

TEST(Jet, ArithmeticMatchesFiniteDifferences) {
  // f(t) = sin(t^2) / (1 + t^2) * cos(t), with all three derivatives.
  auto f = [](double t) {
    const Jet x{t, 1, 0, 0};
    return sin(x * x) / (Jet::constant(1) + x * x) * cos(x);
  };
  const double h = 1e-4;
  for (double t = -1.5; t < 1.5; t += 0.31) {
    const Jet c = f(t), p = f(t + h), m = f(t - h);
    EXPECT_NEAR(c.d1, (p.v - m.v) / (2 * h), 1e-7);
    EXPECT_NEAR(c.d2, (p.d1 - m.d1) / (2 * h), 1e-6);
    EXPECT_NEAR(c.d3, (p.d2 - m.d2) / (2 * h), 1e-5);
  }
}

TEST(BandLimitedNoise, RmsBandAndDeterminism) {
  std::mt19937_64 a(42), b(42), c(43);
  const BandLimitedNoiseConfig config{0.5, 0.2, 3.0, 6};
  const BandLimitedNoise na(config, a), nb(config, b), nc(config, c);
  EXPECT_NEAR(na.rms(), 0.5, 1e-12);
  // Time-average RMS over a long window agrees with the analytic RMS.
  double sum2 = 0;
  int count = 0;
  double max_rate = 0;
  for (double t = 0; t < 2000; t += 0.01, ++count) {
    const Jet j = na.at(t);
    sum2 += j.v * j.v;
    max_rate = std::max(max_rate, std::abs(j.d1));
  }
  EXPECT_NEAR(std::sqrt(sum2 / count), 0.5, 0.03);
  EXPECT_LE(max_rate, na.max_rate());
  EXPECT_GT(max_rate, 0.3 * na.max_rate());  // the bound is not absurdly loose
  EXPECT_EQ(na.at(12.3).v, nb.at(12.3).v);
  EXPECT_NE(na.at(12.3).v, nc.at(12.3).v);
}

}  // namespace
}  // namespace thermolio::sim
