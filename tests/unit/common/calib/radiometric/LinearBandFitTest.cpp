// The K/B fit with the source's emissivity against a camera whose band IS the fit's band: K and B come
// back exactly (closed form: DN = K (eps L(T) + (1 - eps) L(T_amb)) + B), and validation reads 0 error.
#include <gtest/gtest.h>

#include "common/calib/radiometric/LinearBandFit.hpp"
#include "common/radiometry/RadiometricModel.hpp"

namespace thermolio::calib {
namespace {

radiometry::RadiometricParameters band(double k, double b, double lo, double hi) {
  radiometry::RadiometricParameters p;
  p.gain_k = k;
  p.offset_b = b;
  p.band_min_um = lo;
  p.band_max_um = hi;
  return p;
}

std::vector<CalibrationSample> samples_of(const radiometry::RadiometricModel& camera, const BlackbodySource& source,
                                          const std::vector<double>& fit, const std::vector<double>& validation) {
  std::vector<CalibrationSample> s;
  for (double t : fit) s.push_back({t, camera.dn_from_scene(t, source.emissivity, source.ambient_temperature_c), false});
  for (double t : validation)
    s.push_back({t, camera.dn_from_scene(t, source.emissivity, source.ambient_temperature_c), true});
  return s;
}

TEST(LinearBandFit, RecoversKAndBOfACameraWithTheSameBand) {
  const radiometry::RadiometricModel camera(band(150.0, -150.0, 8.0, 14.0));
  const BlackbodySource source{0.98, 22.0};
  const auto samples = samples_of(camera, source, {30, 34, 36, 40, 42, 44, 46, 50}, {32, 38, 48});
  const LinearBandFit fit = fit_linear_band(samples, source, band(1.0, 0.0, 8.0, 14.0));
  EXPECT_NEAR(fit.parameters.gain_k, 150.0, 1e-6);
  EXPECT_NEAR(fit.parameters.offset_b, -150.0, 1e-4);
  EXPECT_EQ(fit.evaluation.fit_count, 8u);
  EXPECT_EQ(fit.evaluation.validation_count, 3u);
  EXPECT_LT(fit.evaluation.max_abs_error_c, 1e-6);
  EXPECT_LT(fit.evaluation.rms_residual_dn, 1e-6);
}

TEST(LinearBandFit, IgnoringTheSourceEmissivityBiasesTheGain) {
  // The same data taken as a perfect blackbody: K' = eps K (2 % low), so a surface of another
  // emissivity reads wrong; the corrected fit does not have that bias.
  const radiometry::RadiometricModel camera(band(150.0, -150.0, 8.0, 14.0));
  const BlackbodySource real{0.98, 22.0};
  const auto samples = samples_of(camera, real, {30, 35, 40, 45, 50}, {});
  const LinearBandFit naive = fit_linear_band(samples, BlackbodySource{1.0, 22.0}, band(1, 0, 8, 14));
  EXPECT_NEAR(naive.parameters.gain_k, 0.98 * 150.0, 1e-6);
}

TEST(LinearBandFit, ValidationPointsAreNotFitted) {
  // A validation point far off the line changes nothing in K and B, and shows as its own error.
  const radiometry::RadiometricModel camera(band(150.0, -150.0, 8.0, 14.0));
  const BlackbodySource source{0.98, 22.0};
  auto samples = samples_of(camera, source, {30, 40, 50}, {45});
  samples.back().dn += 115.0;  // ~1 K
  const LinearBandFit fit = fit_linear_band(samples, source, band(1, 0, 8, 14));
  EXPECT_NEAR(fit.parameters.gain_k, 150.0, 1e-6);
  EXPECT_LT(fit.evaluation.max_abs_error_fit_c, 1e-6);
  EXPECT_NEAR(fit.evaluation.max_abs_error_validation_c, 115.0 / camera.dn_per_kelvin(45) / 0.98, 0.02);
}

TEST(LinearBandFit, RefusesTooFewPointsAndBadSource) {
  const BlackbodySource source{0.98, 22.0};
  EXPECT_THROW(fit_linear_band({{30, 8000, false}, {40, 9000, true}}, source, band(1, 0, 8, 14)), std::invalid_argument);
  EXPECT_THROW(fit_linear_band({{30, 9000, false}, {40, 8000, false}}, source, band(1, 0, 8, 14)), std::invalid_argument);
  EXPECT_THROW(fit_linear_band({{30, 8000, false}, {40, 9000, false}}, BlackbodySource{1.5, 22}, band(1, 0, 8, 14)),
               std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib
