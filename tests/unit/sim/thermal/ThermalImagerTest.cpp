// ThermalImager against independent truth: DN = K * L(T) + B with L from the quadrature over the true
// response (not the imager's table), the temporal noise against NETD, the emissivity mixture, FPN and
// drift, clamping, seeded replay and input validation.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/radiometry/BandRadiance.hpp"
#include "common/radiometry/Planck.hpp"
#include "sim/thermal/ThermalImager.hpp"
#include "tests/unit/support/ExpectThrow.hpp"

namespace thermolio::sim {
namespace {

ThermalImagerConfig small(int width = 32, int height = 24) {
  ThermalImagerConfig c;
  c.width_px = width;
  c.height_px = height;
  return c;
}

std::vector<SceneSample> uniform(const ThermalImager& imager, SceneSample sample) {
  return std::vector<SceneSample>(imager.pixel_count(), sample);
}

double true_radiance(const ThermalImager& imager, double temperature_c) {
  return radiometry::band_radiance_w_m2_sr(imager.true_response(),
                                           radiometry::kelvin_from_celsius(temperature_c));
}

TEST(ThermalImager, NoiselessDnIsGainTimesTrueRadiancePlusOffset) {
  auto config = small();
  config.netd_mk = 0.0;
  ThermalImager imager(config);
  for (double t : {-20.0, 0.0, 25.0, 50.0, 80.0, 150.0}) {
    const double expected = 150.0 * true_radiance(imager, t) - 150.0;
    const auto frame = imager.render(uniform(imager, {t, 1.0, t}), 1.0);
    for (std::uint16_t dn : frame) ASSERT_NEAR(dn, expected, 0.5) << t;
    EXPECT_NEAR(imager.ideal_dn({t, 1.0, t}), expected, 1e-7) << t;
  }
  // The documented operating points of the default gain and offset.
  EXPECT_NEAR(imager.ideal_dn({-20.0, 1.0, 0.0}), 3005.0, 10.0);
  EXPECT_NEAR(imager.ideal_dn({80.0, 1.0, 0.0}), 15120.0, 10.0);
  EXPECT_LT(imager.ideal_dn({80.0, 1.0, 0.0}), 16383.0);
}

// Pooled per-pixel temporal standard deviation over `frames` frames.
double temporal_std_dn(ThermalImager& imager, const std::vector<SceneSample>& scene, int frames,
                       double* mean) {
  const std::size_t n = imager.pixel_count();
  std::vector<double> sum(n, 0.0), sum2(n, 0.0);
  for (int f = 0; f < frames; ++f) {
    const auto frame = imager.render(scene, f * 0.02);
    for (std::size_t i = 0; i < n; ++i) {
      sum[i] += frame[i];
      sum2[i] += static_cast<double>(frame[i]) * frame[i];
    }
  }
  double variance = 0.0, grand = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = sum[i] / frames;
    variance += (sum2[i] - frames * m * m) / (frames - 1);
    grand += m;
  }
  *mean = grand / n;
  return std::sqrt(variance / n);
}

TEST(ThermalImager, TemporalNoiseIsNetdInTemperatureAtEveryTemperature) {
  auto config = small();
  for (double t : {-10.0, 25.0, 60.0}) {
    ThermalImager imager(config);
    const int frames = 400;
    double mean = 0.0;
    const double std_dn = temporal_std_dn(imager, uniform(imager, {t, 1.0, t}), frames, &mean);
    const double dn_per_k = imager.truth_model().dn_per_kelvin(t);
    // Rounding to integers adds the variance of a uniform quantisation error, 1/12 DN^2.
    const double expected_dn = std::sqrt(std::pow(0.035 * dn_per_k, 2) + 1.0 / 12.0);
    // The standard error of a standard deviation from N samples is sigma / sqrt(2 N): 0.11 % here; allow 5.
    const double samples = static_cast<double>(imager.pixel_count()) * (frames - 1);
    const double bound = 5.0 / std::sqrt(2.0 * samples);
    EXPECT_NEAR(std_dn / expected_dn, 1.0, bound) << t;
    std::printf("  %5.1f C: temporal std %.3f DN = %.2f mK (dDN/dT %.1f DN/K)\n", t, std_dn,
                1e3 * std_dn / dn_per_k, dn_per_k);
    // Unbiased: the mean of many frames is the ideal DN.
    EXPECT_NEAR(mean, imager.ideal_dn({t, 1.0, t}), 5.0 * expected_dn / std::sqrt(samples)) << t;
  }
}

TEST(ThermalImager, EmissivityMixesObjectAndReflectedRadiance) {
  auto config = small(8, 8);
  config.netd_mk = 0.0;
  ThermalImager imager(config);
  const double blackbody = imager.ideal_dn({40.0, 1.0, 40.0});
  // A 40 C surface of emissivity 0.9 under a -20 C sky reads low; beside a 70 C wall it reads high.
  const double under_sky = imager.ideal_dn({40.0, 0.9, -20.0});
  const double near_wall = imager.ideal_dn({40.0, 0.9, 70.0});
  EXPECT_LT(under_sky, blackbody - 50.0);
  EXPECT_GT(near_wall, blackbody + 50.0);
  EXPECT_NEAR(under_sky,
              150.0 * (0.9 * true_radiance(imager, 40.0) + 0.1 * true_radiance(imager, -20.0)) - 150.0, 1e-7);
  // Reflected temperature equal to the object's: emissivity makes no difference.
  EXPECT_NEAR(imager.ideal_dn({40.0, 0.6, 40.0}), blackbody, 1e-7);
  const auto frame = imager.render(uniform(imager, {40.0, 0.9, -20.0}), 0.0);
  for (std::uint16_t dn : frame) EXPECT_NEAR(dn, under_sky, 0.5);
  // The sky is a blackbody at its own temperature.
  EXPECT_NEAR(imager.ideal_dn(SceneSample::sky(-45.0)), 150.0 * true_radiance(imager, -45.0) - 150.0, 1e-7);
}

TEST(ThermalImager, SameSeedSameFramesOtherSeedOtherFrames) {
  auto config = small();
  config.fpn_sigma_dn = 3.0;
  ThermalImager a(config), b(config);
  config.seed = 2;
  ThermalImager c(config);
  const auto scene = uniform(a, {25.0, 0.95, 10.0});
  for (int f = 0; f < 3; ++f) {
    const auto fa = a.render(scene, f * 0.02), fb = b.render(scene, f * 0.02), fc = c.render(scene, f * 0.02);
    EXPECT_EQ(fa, fb) << f;
    EXPECT_NE(fa, fc) << f;
  }
}

TEST(ThermalImager, FixedPatternHasItsSigmaAndTurnsSlowly) {
  auto config = small(64, 64);
  config.netd_mk = 0.0;
  config.fpn_sigma_dn = 6.0;
  config.fpn_period_s = 1200.0;
  ThermalImager imager(config);
  const std::size_t n = imager.pixel_count();
  auto pattern = [&](double t) {
    std::vector<double> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = imager.fixed_pattern_dn(i, t);
    return p;
  };
  auto correlation = [&](const std::vector<double>& x, const std::vector<double>& y) {
    double xy = 0, xx = 0, yy = 0;
    for (std::size_t i = 0; i < n; ++i) xy += x[i] * y[i], xx += x[i] * x[i], yy += y[i] * y[i];
    return xy / std::sqrt(xx * yy);
  };
  const auto p0 = pattern(0.0), p1 = pattern(1.0), quarter = pattern(300.0);
  double sum2 = 0;
  for (double v : p0) sum2 += v * v;
  EXPECT_NEAR(std::sqrt(sum2 / n), 6.0, 6.0 * 5.0 / std::sqrt(2.0 * n));
  EXPECT_GT(correlation(p0, p1), 0.9999);                          // a second later: the same pattern
  EXPECT_NEAR(correlation(p0, quarter), 0.0, 5.0 / std::sqrt(n));  // a quarter turn later: a new one
  // The frame carries it.
  const auto scene = uniform(imager, {25.0, 1.0, 25.0});
  const auto frame = imager.render(scene, 0.0);
  const double ideal = imager.ideal_dn(scene[0]);
  for (std::size_t i = 0; i < n; ++i) ASSERT_NEAR(frame[i], ideal + p0[i], 0.5) << i;
}

TEST(ThermalImager, OffsetDriftsLinearlyWithTime) {
  auto config = small(8, 8);
  config.netd_mk = 0.0;
  config.offset_drift_dn_per_min = 12.0;
  ThermalImager imager(config);
  const auto scene = uniform(imager, {25.0, 1.0, 25.0});
  const double ideal = imager.ideal_dn(scene[0]);
  EXPECT_NEAR(imager.render(scene, 0.0)[0], ideal, 0.5);
  EXPECT_NEAR(imager.render(scene, 300.0)[0], ideal + 60.0, 0.5);
}

TEST(ThermalImager, ClampsToTheBitRange) {
  auto config = small(4, 4);
  config.netd_mk = 0.0;
  config.bits = 14;
  ThermalImager fourteen(config);
  EXPECT_EQ(fourteen.max_dn(), 16383);
  EXPECT_EQ(fourteen.render(uniform(fourteen, {150.0, 1.0, 0.0}), 0.0)[0], 16383);
  config.bits = 16;
  ThermalImager sixteen(config);
  EXPECT_NEAR(sixteen.render(uniform(sixteen, {150.0, 1.0, 0.0}), 0.0)[0],
              sixteen.ideal_dn({150.0, 1.0, 0.0}), 0.5);
  config.offset_dn = -5000.0;
  ThermalImager dark(config);
  EXPECT_EQ(dark.render(uniform(dark, SceneSample::sky(-60.0)), 0.0)[0], 0);
}

TEST(ThermalImager, RejectsBadConfigAndScenes) {
  auto expect_field = [](ThermalImagerConfig c, const std::string& field) {
    test::expect_throw_naming([&] { ThermalImager imager(c); }, field);
  };
  auto c = small();
  c.bits = 12;
  expect_field(c, "bits");
  c = small();
  c.netd_mk = -1.0;
  expect_field(c, "netd_mk");
  c = small();
  c.fpn_period_s = 0.0;
  expect_field(c, "fpn_period_s");
  c = small();
  c.gain_dn_per_w_m2_sr = 0.0;
  expect_field(c, "gain_dn_per_w_m2_sr");
  c = small();
  c.width_px = 0;
  expect_field(c, "width_px");
  c = small();
  c.response.cut_on_width_um = 0.0;
  expect_field(c, "ThermalImagerConfig.response.cut_on_width_um");
  c = small();
  c.table.step_k = -0.25;
  expect_field(c, "ThermalImagerConfig.table.step_k");
  c = small();
  c.offset_drift_dn_per_min = NAN;
  expect_field(c, "offset_drift_dn_per_min");

  ThermalImager imager(small());
  EXPECT_THROW(imager.render(std::vector<SceneSample>(10), 0.0), std::invalid_argument);
  auto scene = uniform(imager, {25.0, 1.0, 25.0});
  EXPECT_THROW(imager.render(scene, -1.0), std::invalid_argument);
  scene[37].emissivity = 0.0;
  test::expect_throw_naming([&] { imager.render(scene, 0.0); }, "pixel 37");
  scene[37] = {500.0, 1.0, 25.0};
  test::expect_throw_naming<std::out_of_range>([&] { imager.render(scene, 0.0); }, "pixel 37 (u 5, v 1)");
  EXPECT_THROW(imager.ideal_dn({25.0, 1.5, 25.0}), std::invalid_argument);
  EXPECT_THROW(imager.ideal_dn({-150.0, 1.0, 25.0}), std::out_of_range);
  scene[37] = {25.0, 0.5, NAN};
  EXPECT_THROW(imager.render(scene, 0.0), std::out_of_range);
}

}  // namespace
}  // namespace thermolio::sim
