// The effective band against three cameras: one with a known rectangular band (its edges come back), the
// simulator's true response, and a camera following FLIR's published Planck-constant model
//   DN = R1 / (R2 (exp(B / T) - F)) - O
// with the constants ExifTool reads from a FLIR file (PlanckR1 21106.77, PlanckR2 0.012545258, PlanckB 1501,
// PlanckF 1, PlanckO -7340). Over 30..50 C the paper's 8-14 um fit holds for all of them; outside it drifts
// (the issue: ~0.5 C at 10 and 70 C against the FLIR curve); the effective band fitted over -10..70 C holds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

#include "common/calib/radiometric/EffectiveBandFit.hpp"
#include "common/calib/radiometric/TruthComparison.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "sim/thermal/ThermalImager.hpp"

namespace thermolio::calib {
namespace {

using TruthDn = std::function<double(double)>;

radiometry::RadiometricParameters nominal() {
  radiometry::RadiometricParameters p;
  p.gain_k = 1.0;
  return p;
}

std::vector<CalibrationSample> perfect_blackbody_samples(const TruthDn& dn, double from, double step, double to) {
  std::vector<CalibrationSample> s;
  for (double t = from; t <= to + 1e-9; t += step) s.push_back({t, dn(t), false});
  return s;
}

double flir_dn(double temperature_c) {
  const double r1 = 21106.77, r2 = 0.012545258, b = 1501.0, f = 1.0, o = -7340.0;
  return r1 / (r2 * (std::exp(b / (temperature_c + 273.15)) - f)) - o;
}

TEST(EffectiveBandFit, RecoversAKnownRectangularBand) {
  radiometry::RadiometricParameters truth = nominal();
  truth.gain_k = 150.0;
  truth.offset_b = -150.0;
  truth.band_min_um = 7.6;
  truth.band_max_um = 13.2;
  const radiometry::RadiometricModel camera(truth);
  const BlackbodySource source{0.98, 22.0};
  std::vector<CalibrationSample> samples;
  for (double t = -10; t <= 70; t += 10) samples.push_back({t, camera.dn_from_scene(t, 0.98, 22.0), false});
  const EffectiveBandFit fit = fit_effective_band(samples, source, nominal());
  ASSERT_TRUE(fit.converged) << fit.verdict;
  EXPECT_NEAR(fit.parameters.band_min_um, 7.6, 2e-3);
  EXPECT_NEAR(fit.parameters.band_max_um, 13.2, 2e-3);
  EXPECT_NEAR(fit.parameters.gain_k, 150.0, 0.05);
  EXPECT_LT(fit.evaluation.max_abs_error_c, 1e-4);
}

struct RangeErrors {
  double band_inside = 0, band_outside = 0, band_at_10 = 0, band_at_70 = 0, wide = 0;
};

RangeErrors errors_against(const TruthDn& dn, const char* name) {
  const BlackbodySource blackbody{1.0, 22.0};
  const LinearBandFit band = fit_linear_band(perfect_blackbody_samples(dn, 30, 2, 50), blackbody, nominal());
  const EffectiveBandFit wide = fit_effective_band(perfect_blackbody_samples(dn, -10, 10, 70), blackbody, nominal());
  EXPECT_TRUE(wide.converged) << wide.verdict;
  RangeErrors e;
  e.band_inside = compare_with_truth(band.parameters, dn, 30, 50, 0.5, "").max_abs_error_c;
  const auto outside = compare_with_truth(band.parameters, dn, -10, 70, 0.5, "");
  e.band_outside = outside.max_abs_error_c;
  for (std::size_t i = 0; i < outside.curve.temperature_c.size(); ++i) {
    if (outside.curve.temperature_c[i] == 10.0) e.band_at_10 = outside.curve.error_c[i];
    if (outside.curve.temperature_c[i] == 70.0) e.band_at_70 = outside.curve.error_c[i];
  }
  e.wide = compare_with_truth(wide.parameters, dn, -10, 70, 0.5, "").max_abs_error_c;
  std::printf("  %s: 8-14 um fit on 30..50 C: max |dT| %.4f C inside, %.4f C over -10..70 (%+.3f at 10 C, %+.3f at "
              "70 C); effective band %.3f-%.3f um: %.6f C over -10..70\n",
              name, e.band_inside, e.band_outside, e.band_at_10, e.band_at_70, wide.parameters.band_min_um,
              wide.parameters.band_max_um, e.wide);
  return e;
}

TEST(EffectiveBandFit, FlirPlanckCurveDriftsOutsideTheFittedRangeAndTheWideModelHolds) {
  const RangeErrors e = errors_against(flir_dn, "FLIR Planck curve");
  EXPECT_LT(e.band_inside, 0.05);
  // The figure: about half a kelvin at 10 and 70 C.
  EXPECT_GT(std::abs(e.band_at_10), 0.2);
  EXPECT_GT(std::abs(e.band_at_70), 0.2);
  EXPECT_LT(e.wide, 0.15);
}

TEST(EffectiveBandFit, SimulatedCamerasTrueResponse) {
  sim::ThermalImagerConfig c;
  c.width_px = c.height_px = 1;
  c.netd_mk = 0;
  const sim::ThermalImager imager(c);
  const RangeErrors e = errors_against([&](double t) { return imager.truth_model().dn_from_temperature_c(t); },
                                       "simulated camera");
  EXPECT_LT(e.band_inside, 0.05);
  EXPECT_GT(e.band_outside, 0.15);
  EXPECT_LT(e.wide, 0.05);
}

TEST(EffectiveBandFit, RefusesTooFewOrTooNarrowSetPoints) {
  const BlackbodySource source{0.98, 22.0};
  EXPECT_THROW(fit_effective_band(perfect_blackbody_samples(flir_dn, 30, 10, 50), source, nominal()),
               std::invalid_argument);  // 3 points
  EXPECT_THROW(fit_effective_band(perfect_blackbody_samples(flir_dn, 30, 1, 35), source, nominal()),
               std::invalid_argument);  // 5 K span
}

}  // namespace
}  // namespace thermolio::calib
