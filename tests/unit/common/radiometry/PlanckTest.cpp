// Planck's law against values computed independently (mpmath, 30 digits, from the SI constants), Wien's
// displacement law and the Stefan-Boltzmann law.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/radiometry/BandRadiance.hpp"
#include "common/radiometry/Planck.hpp"

namespace thermolio::radiometry {
namespace {

TEST(Planck, MatchesIndependentValues) {
  // mpmath: 2 h c^2 / lambda^5 / (exp(h c / (lambda k T)) - 1), per um.
  EXPECT_NEAR(planck_spectral_radiance_w_m2_sr_um(10.0, 300.0), 9.92403333007069, 1e-12);
  EXPECT_NEAR(planck_spectral_radiance_w_m2_sr_um(8.0, 253.15), 2.98845017695080, 1e-12);
  EXPECT_NEAR(planck_spectral_radiance_w_m2_sr_um(14.0, 353.15), 12.7578343598261, 1e-11);
  // Far Wien tail underflows to zero instead of producing NaN.
  EXPECT_EQ(planck_spectral_radiance_w_m2_sr_um(0.01, 10.0), 0.0);
  EXPECT_EQ(planck_spectral_radiance_derivative_w_m2_sr_um_k(0.01, 10.0), 0.0);
}

TEST(Planck, DerivativeMatchesFiniteDifference) {
  for (double lambda : {7.5, 10.0, 13.5}) {
    for (double t : {230.0, 300.0, 420.0}) {
      const double h = 1e-3;
      const double numeric = (planck_spectral_radiance_w_m2_sr_um(lambda, t + h) -
                              planck_spectral_radiance_w_m2_sr_um(lambda, t - h)) /
                             (2 * h);
      EXPECT_NEAR(planck_spectral_radiance_derivative_w_m2_sr_um_k(lambda, t), numeric, 1e-8 * numeric);
    }
  }
}

TEST(Planck, PeakFollowsWiensDisplacementLaw) {
  for (double t : {250.0, 300.0, 1000.0, 5778.0}) {
    // Golden-section search for the maximum of B(lambda) between b/(2T) and 2b/T.
    double lo = 0.5 * kWienDisplacement_um_K / t, hi = 2.0 * kWienDisplacement_um_K / t;
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    for (int i = 0; i < 200; ++i) {
      const double a = hi - g * (hi - lo), b = lo + g * (hi - lo);
      (planck_spectral_radiance_w_m2_sr_um(a, t) > planck_spectral_radiance_w_m2_sr_um(b, t) ? hi : lo) =
          (planck_spectral_radiance_w_m2_sr_um(a, t) > planck_spectral_radiance_w_m2_sr_um(b, t) ? b : a);
    }
    EXPECT_NEAR(0.5 * (lo + hi) * t, kWienDisplacement_um_K, 1e-3) << t;
  }
}

TEST(Planck, WideBandIntegralGivesStefanBoltzmann) {
  // pi * integral of B over 0.1 um .. 1 mm is the hemispherical exitance sigma T^4 less the tails
  // (< 1e-5 of it at these temperatures).
  const auto wide = SpectralResponse::rectangular(0.1, 1000.0);
  for (double t : {250.0, 300.0, 500.0}) {
    const double exitance = std::numbers::pi * band_radiance_w_m2_sr(wide, t);
    const double sigma_t4 = kStefanBoltzmann_W_m2_K4 * std::pow(t, 4);
    EXPECT_NEAR(exitance / sigma_t4, 1.0, 1e-3) << t;  // the 0.1 % of the brief
    EXPECT_NEAR(exitance / sigma_t4, 1.0, 2e-5) << t;  // what it actually reaches
  }
}

}  // namespace
}  // namespace thermolio::radiometry
