// Band radiance against the exact series form of the Planck integral, tabulated responses against a brute
// force integration, and the look-up table (forward, slope, inverse) against the quadrature.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include "common/radiometry/BandRadiance.hpp"
#include "common/radiometry/BandRadianceTable.hpp"
#include "common/radiometry/Planck.hpp"

namespace thermolio::radiometry {
namespace {

// integral_x^inf t^3 / (e^t - 1) dt = sum_n e^{-n x} (x^3/n + 3x^2/n^2 + 6x/n^3 + 6/n^4).
double planck_tail(double x) {
  double sum = 0.0;
  for (int n = 1; n < 2000; ++n) {
    const double term = std::exp(-n * x) * (x * x * x / n + 3 * x * x / (n * n) + 6 * x / (1.0 * n * n * n) +
                                            6 / (1.0 * n * n * n * n));
    sum += term;
    if (term < 1e-18 * sum) break;
  }
  return sum;
}

// Exact radiance of a blackbody between lambda1 and lambda2 (um), W/(m^2 sr).
double series_band_radiance(double lambda1_um, double lambda2_um, double t_k) {
  const double scale = 2.0 * std::pow(kBoltzmann_J_K * t_k, 4) /
                       (std::pow(kPlanck_J_s, 3) * kSpeedOfLight_m_s * kSpeedOfLight_m_s);
  return scale * (planck_tail(kC2_um_K / (lambda2_um * t_k)) - planck_tail(kC2_um_K / (lambda1_um * t_k)));
}

TEST(BandRadiance, RectangularBandMatchesTheSeries) {
  const auto band = SpectralResponse::rectangular(8.0, 14.0);
  for (double t : {213.15, 253.15, 300.0, 353.15, 423.15, 573.15}) {
    const double exact = series_band_radiance(8.0, 14.0, t);
    EXPECT_NEAR(band_radiance_w_m2_sr(band, t), exact, 1e-11 * exact) << t;
  }
  // 8-14 um holds about 37.6 % of a 300 K blackbody's radiance (the textbook LWIR fraction).
  const double total = kStefanBoltzmann_W_m2_K4 * std::pow(300.0, 4) / std::numbers::pi;
  EXPECT_NEAR(band_radiance_w_m2_sr(band, 300.0) / total, 0.376, 0.002);
}

TEST(BandRadiance, TabulatedResponseMatchesBruteForce) {
  const auto triangle = SpectralResponse::tabulated({7.0, 10.0, 13.0, 14.0}, {0.0, 1.0, 0.6, 0.2});
  EXPECT_DOUBLE_EQ(triangle.response_at(8.5), 0.5);
  EXPECT_DOUBLE_EQ(triangle.response_at(13.5), 0.4);
  EXPECT_DOUBLE_EQ(triangle.response_at(14.0), 0.2);
  EXPECT_EQ(triangle.response_at(6.9), 0.0);
  EXPECT_EQ(triangle.response_at(14.01), 0.0);
  for (double t : {250.0, 320.0}) {
    // Composite Simpson with 200 000 intervals.
    const int n = 200000;
    const double a = 7.0, b = 14.0, h = (b - a) / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double lambda = a + i * h;
      const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      sum += w * triangle.response_at(lambda) * planck_spectral_radiance_w_m2_sr_um(lambda, t);
    }
    const double brute = sum * h / 3.0;
    EXPECT_NEAR(band_radiance_w_m2_sr(triangle, t), brute, 1e-9 * brute) << t;
  }
}

TEST(BandRadiance, RejectsBadInput) {
  EXPECT_THROW(SpectralResponse::rectangular(14.0, 8.0), std::invalid_argument);
  EXPECT_THROW(SpectralResponse::rectangular(0.0, 8.0), std::invalid_argument);
  EXPECT_THROW(SpectralResponse::tabulated({8.0, 8.0}, {1.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(SpectralResponse::tabulated({8.0, 9.0}, {1.0, -0.1}), std::invalid_argument);
  EXPECT_THROW(SpectralResponse::tabulated({8.0, 9.0}, {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(SpectralResponse::tabulated({8.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(SpectralResponse::tabulated({8.0, 9.0}, {1.0}), std::invalid_argument);
  EXPECT_THROW(band_radiance_w_m2_sr(SpectralResponse::rectangular(8, 14), -1.0), std::invalid_argument);
  EXPECT_THROW(band_radiance_w_m2_sr(SpectralResponse::rectangular(8, 14), NAN), std::invalid_argument);
}

TEST(BandRadianceTable, ForwardSlopeAndInverseMatchTheQuadrature) {
  const auto band = SpectralResponse::rectangular(8.0, 14.0);
  const BandRadianceTable table(band);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> temperature_c(-40.0, 150.0);
  double worst_inverse_k = 0.0, worst_round_trip_k = 0.0;
  for (int i = 0; i < 300; ++i) {
    const double t = temperature_c(rng);
    const double exact = band_radiance_w_m2_sr(band, kelvin_from_celsius(t));
    EXPECT_NEAR(table.radiance_w_m2_sr(t), exact, 1e-10 * exact) << t;
    const double exact_slope = band_radiance_derivative_w_m2_sr_k(band, kelvin_from_celsius(t));
    EXPECT_NEAR(table.radiance_derivative_w_m2_sr_k(t), exact_slope, 1e-5 * exact_slope) << t;
    worst_inverse_k = std::max(worst_inverse_k, std::abs(table.temperature_c_from_radiance(exact) - t));
    worst_round_trip_k = std::max(worst_round_trip_k,
                                  std::abs(table.temperature_c_from_radiance(table.radiance_w_m2_sr(t)) - t));
  }
  EXPECT_LT(worst_inverse_k, 1e-6);  // the brief asks < 1 mK; the table is three decades better
  EXPECT_LT(worst_round_trip_k, 1e-9);
  // Nodes and range ends.
  EXPECT_NEAR(table.temperature_c_from_radiance(table.min_radiance_w_m2_sr()), -100.0, 1e-9);
  EXPECT_NEAR(table.temperature_c_from_radiance(table.max_radiance_w_m2_sr()), 300.0, 1e-9);
  EXPECT_NEAR(table.temperature_c_from_radiance(table.radiance_w_m2_sr(25.0)), 25.0, 1e-9);
}

TEST(BandRadianceTable, IsStrictlyMonotone) {
  const BandRadianceTable table(SpectralResponse::rectangular(8.0, 14.0));
  double previous = 0.0;
  for (double t = -100.0; t <= 300.0; t += 0.013) {
    const double l = table.radiance_w_m2_sr(t);
    EXPECT_GT(l, previous) << t;
    EXPECT_GT(table.radiance_derivative_w_m2_sr_k(t), 0.0) << t;
    previous = l;
  }
}

TEST(BandRadianceTable, RejectsOutOfRangeAndBadConfig) {
  const BandRadianceTable table(SpectralResponse::rectangular(8.0, 14.0));
  EXPECT_THROW(table.radiance_w_m2_sr(-100.5), std::out_of_range);
  EXPECT_THROW(table.radiance_w_m2_sr(300.5), std::out_of_range);
  EXPECT_THROW(table.radiance_w_m2_sr(NAN), std::out_of_range);
  EXPECT_THROW(table.temperature_c_from_radiance(0.0), std::out_of_range);
  EXPECT_THROW(table.temperature_c_from_radiance(1e6), std::out_of_range);
  EXPECT_THROW(BandRadianceTable(SpectralResponse::rectangular(8, 14), {-300.0, 100.0, 0.25}),
               std::invalid_argument);
  EXPECT_THROW(BandRadianceTable(SpectralResponse::rectangular(8, 14), {0.0, -1.0, 0.25}),
               std::invalid_argument);
  EXPECT_THROW(BandRadianceTable(SpectralResponse::rectangular(8, 14), {0.0, 10.0, 0.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::radiometry
