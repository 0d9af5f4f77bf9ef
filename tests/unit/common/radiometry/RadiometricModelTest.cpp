// DN <-> temperature: the calibration equation DN = K L(T) + B checked against the quadrature, the inverse,
// the emissivity / reflected-temperature correction, and validation.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/radiometry/BandRadiance.hpp"
#include "common/radiometry/Planck.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "tests/unit/support/ExpectThrow.hpp"

namespace thermolio::radiometry {
namespace {

RadiometricParameters parameters() {
  RadiometricParameters p;
  p.gain_k = 280.0;
  p.offset_b = -1500.0;
  return p;
}

TEST(RadiometricModel, ForwardIsTheCalibrationEquation) {
  const RadiometricModel model(parameters());
  const auto band = SpectralResponse::rectangular(8.0, 14.0);
  for (double t : {-40.0, 0.0, 30.0, 50.0, 150.0}) {
    const double expected = 280.0 * band_radiance_w_m2_sr(band, kelvin_from_celsius(t)) - 1500.0;
    EXPECT_NEAR(model.dn_from_temperature_c(t), expected, 1e-8) << t;
  }
}

TEST(RadiometricModel, InverseRecoversTheTemperatureBelowOneMillikelvin) {
  const RadiometricModel model(parameters());
  const auto band = SpectralResponse::rectangular(8.0, 14.0);
  double worst_k = 0.0;
  for (double t = -40.0; t <= 150.0; t += 0.37) {
    // DN from the exact quadrature, inverted through the table.
    const double dn = 280.0 * band_radiance_w_m2_sr(band, kelvin_from_celsius(t)) - 1500.0;
    worst_k = std::max(worst_k, std::abs(model.temperature_from_dn(dn) - t));
    worst_k = std::max(worst_k, std::abs(model.temperature_from_dn(model.dn_from_temperature_c(t)) - t));
  }
  EXPECT_LT(worst_k, 1e-3);
  EXPECT_LT(worst_k, 1e-6);
}

TEST(RadiometricModel, DnIsMonotoneInTemperature) {
  const RadiometricModel model(parameters());
  double previous = -1e300;
  for (double t = -40.0; t <= 150.0; t += 0.05) {
    const double dn = model.dn_from_temperature_c(t);
    EXPECT_GT(dn, previous) << t;
    previous = dn;
    EXPECT_GT(model.dn_per_kelvin(t), 0.0);
  }
  // The slope is the derivative of the forward model.
  for (double t : {-30.0, 25.0, 120.0}) {
    const double numeric =
        (model.dn_from_temperature_c(t + 0.01) - model.dn_from_temperature_c(t - 0.01)) / 0.02;
    EXPECT_NEAR(model.dn_per_kelvin(t), numeric, 1e-6 * numeric) << t;
  }
}

TEST(RadiometricModel, EmissivityCorrectionRoundTrips) {
  const RadiometricModel model(parameters());
  for (double emissivity : {0.3, 0.85, 0.95, 1.0}) {
    for (double object_c : {-10.0, 20.0, 60.0}) {
      for (double reflected_c : {-30.0, 20.0, 40.0}) {
        const double dn = model.dn_from_scene(object_c, emissivity, reflected_c);
        EXPECT_NEAR(model.object_temperature_from_dn(dn, emissivity, reflected_c), object_c, 1e-6)
            << emissivity << " " << object_c << " " << reflected_c;
      }
    }
  }
}

TEST(RadiometricModel, LowEmissivityPullsTheReadingTowardsTheSurroundings) {
  const RadiometricModel model(parameters());
  // A warm surface reflecting a cold sky reads colder than it is, a cold one reflecting warm walls warmer.
  const double warm = model.temperature_from_dn(model.dn_from_scene(40.0, 0.9, -20.0));
  EXPECT_LT(warm, 40.0);
  EXPECT_GT(warm, -20.0);
  const double cold = model.temperature_from_dn(model.dn_from_scene(0.0, 0.9, 25.0));
  EXPECT_GT(cold, 0.0);
  // Ignoring emissivity 0.95 at 40 C against 20 C surroundings costs about a kelvin.
  EXPECT_NEAR(model.temperature_from_dn(model.dn_from_scene(40.0, 0.95, 20.0)), 39.0, 0.4);
}

TEST(RadiometricModel, RejectsBadParametersAndOutOfRangeDn) {
  auto expect_field = [](RadiometricParameters p, const std::string& field) {
    test::expect_throw_naming([&] { RadiometricModel model(p); }, field);
  };
  auto p = parameters();
  p.gain_k = 0.0;
  expect_field(p, "gain_k");
  p = parameters();
  p.offset_b = NAN;
  expect_field(p, "offset_b");
  p = parameters();
  p.band_max_um = 7.0;
  expect_field(p, "band_max_um");
  p = parameters();
  p.default_emissivity = 1.5;
  expect_field(p, "default_emissivity");

  const RadiometricModel model(parameters());
  EXPECT_THROW(model.temperature_from_dn(-1e6), std::out_of_range);
  EXPECT_THROW(model.temperature_from_dn(1e9), std::out_of_range);
  EXPECT_THROW(model.temperature_from_dn(NAN), std::out_of_range);
  EXPECT_THROW(model.object_temperature_from_dn(8000.0, 0.0, 20.0), std::invalid_argument);
  EXPECT_THROW(model.dn_from_scene(20.0, 1.2, 20.0), std::invalid_argument);
  EXPECT_THROW(model.dn_from_temperature_c(500.0), std::out_of_range);
}

}  // namespace
}  // namespace thermolio::radiometry
