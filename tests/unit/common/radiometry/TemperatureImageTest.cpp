// Whole frames DN -> degC against the quadrature: a frame rendered from known temperatures (DN = K (eps L(T)
// + (1 - eps) L(T_r)) + B over the exact band integral, rounded to whole DN) comes back within the DN
// rounding; unconvertible DN are -inf on the cold side and +inf on the hot side; bad input is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "common/radiometry/BandRadiance.hpp"
#include "common/radiometry/Planck.hpp"
#include "common/radiometry/TemperatureImage.hpp"
#include "tests/unit/support/ExpectThrow.hpp"

namespace thermolio::radiometry {
namespace {

constexpr double kImageGain = 280.0, kImageOffset = -1500.0;

RadiometricParameters image_parameters() {
  RadiometricParameters p;
  p.gain_k = kImageGain;
  p.offset_b = kImageOffset;
  return p;
}

double quadrature_radiance(double temperature_c) {
  return band_radiance_w_m2_sr(SpectralResponse::rectangular(8.0, 14.0), kelvin_from_celsius(temperature_c));
}

TEST(TemperatureImage, EveryPixelComesBackWithinItsDnRounding) {
  const RadiometricModel model(image_parameters());
  const SurfaceCorrection correction{0.93, 25.0};
  const int w = 40, h = 30;
  std::vector<double> truth_c(w * h);
  std::vector<uint16_t> dn(w * h);
  for (int i = 0; i < w * h; ++i) {
    truth_c[i] = -10.0 + 60.0 * i / (w * h - 1.0) + 0.37 * std::sin(0.7 * i);
    const double radiance =
        correction.emissivity * quadrature_radiance(truth_c[i]) +
        (1.0 - correction.emissivity) * quadrature_radiance(correction.reflected_temperature_c);
    dn[i] = static_cast<uint16_t>(std::lround(kImageGain * radiance + kImageOffset));
  }
  const TemperatureImage image = temperature_image(dn, w, h, model, correction);
  ASSERT_EQ(image.width_px, w);
  ASSERT_EQ(image.height_px, h);
  ASSERT_EQ(image.temperature_c.size(), dn.size());
  for (int i = 0; i < w * h; ++i) {
    // Half a DN, in kelvin at this temperature (dDN/dT of the object term from the quadrature).
    const double dn_per_k =
        kImageGain * correction.emissivity *
        (quadrature_radiance(truth_c[i] + 0.01) - quadrature_radiance(truth_c[i] - 0.01)) / 0.02;
    EXPECT_NEAR(image.temperature_c[i], truth_c[i], 0.5 / dn_per_k + 2e-3) << "pixel " << i;
  }
}

TEST(TemperatureImage, UnconvertibleDnAreInfiniteOnTheirSide) {
  // A low gain and a positive offset put both ends of the table (-100 .. 300 degC) inside 0 .. 65535.
  RadiometricParameters p;
  p.gain_k = 100.0;
  p.offset_b = 1000.0;
  const RadiometricModel model(p);
  ASSERT_GT(model.dn_from_temperature_c(-100.0), 1.0);
  ASSERT_LT(model.dn_from_temperature_c(300.0), 65534.0);
  const uint16_t middle = static_cast<uint16_t>(std::lround(model.dn_from_temperature_c(20.0)));
  const std::vector<uint16_t> dn = {0, middle, 65535, middle};
  const TemperatureImage image = temperature_image(dn, 2, 2, model, {1.0, 20.0});
  EXPECT_TRUE(std::isinf(image.temperature_c[0]) && image.temperature_c[0] < 0) << image.temperature_c[0];
  EXPECT_NEAR(image.temperature_c[1], 20.0, 0.2);  // one DN is ~0.1 K at this gain
  EXPECT_TRUE(std::isinf(image.temperature_c[2]) && image.temperature_c[2] > 0) << image.temperature_c[2];
  EXPECT_EQ(image.temperature_c[3], image.temperature_c[1]);
}

TEST(TemperatureImage, RefusesAWrongSizeAndEmissivity) {
  const RadiometricModel model(image_parameters());
  const std::vector<uint16_t> dn(12, 9000);
  test::expect_throw_naming([&] { temperature_image(dn, 4, 4, model, {}); }, "4 x 4");
  test::expect_throw_naming([&] { temperature_image(dn, 4, 3, model, {0.0, 20.0}); }, "emissivity");
  EXPECT_TRUE(temperature_image({}, 0, 0, model, {}).temperature_c.empty());
}

}  // namespace
}  // namespace thermolio::radiometry
