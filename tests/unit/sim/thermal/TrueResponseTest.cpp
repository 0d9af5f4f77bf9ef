// The simulated camera's true spectral response is not the calibration's 8-14 um rectangle: its shape as
// documented, and the temperature error a rectangular-band calibration (paper §3.2: fit DN = K L(T) + B
// over 30..50 C) inherits from that difference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "common/radiometry/RadiometricModel.hpp"
#include "sim/thermal/MicrobolometerResponse.hpp"
#include "sim/thermal/ThermalImager.hpp"

namespace thermolio::sim {
namespace {

TEST(TrueResponse, HasSoftEdgesAndDiffersFromTheRectangle) {
  const auto r = microbolometer_response();
  double peak = 0.0;
  for (double w = 6.5; w <= 15.5; w += 0.01) peak = std::max(peak, r.response_at(w));
  EXPECT_NEAR(peak, 1.0, 1e-12);
  // Rising edge: 50 % near 7.7 um, 10-90 % spread over more than half a micrometre (not a step).
  EXPECT_GT(r.response_at(7.7), 0.30);
  EXPECT_LT(r.response_at(7.7), 0.50);
  EXPECT_LT(r.response_at(7.2), 0.10);
  EXPECT_GT(r.response_at(8.3), 0.70);
  // Falling edge around 13.6 um, still passing a little beyond 14 um.
  EXPECT_GT(r.response_at(13.0), 0.75);
  EXPECT_GT(r.response_at(14.0), 0.05);
  EXPECT_LT(r.response_at(14.5), 0.05);
  // Cavity absorption peaks near 10 um; the ripple makes the top uneven.
  EXPECT_GT(r.response_at(10.5), 0.95);
  EXPECT_LT(r.response_at(12.5), 0.90);
  EXPECT_LT(r.response_at(6.5), 0.002);
  EXPECT_LT(r.response_at(15.5), 0.002);
}

TEST(TrueResponse, RectangularCalibrationHasASmallNonZeroTemperatureError) {
  ThermalImagerConfig config;
  config.width_px = config.height_px = 1;
  config.netd_mk = 0.0;
  const ThermalImager imager(config);
  // The paper's calibration: blackbody set points 30..50 C, noise-free DN, least squares on L_rect(T).
  const radiometry::RadiometricModel unit_rect(radiometry::RadiometricParameters{1.0, 0.0, 8.0, 14.0, 0.95, {}, {}});
  std::vector<double> l, dn;
  for (double t = 30.0; t <= 50.0; t += 2.0) {
    l.push_back(unit_rect.table().radiance_w_m2_sr(t));
    dn.push_back(imager.ideal_dn({t, 1.0, t}));
  }
  double sl = 0, sd = 0, sll = 0, sld = 0;
  const double n = static_cast<double>(l.size());
  for (std::size_t i = 0; i < l.size(); ++i) sl += l[i], sd += dn[i], sll += l[i] * l[i], sld += l[i] * dn[i];
  const double k = (n * sld - sl * sd) / (n * sll - sl * sl);
  const double b = (sd - k * sl) / n;
  const radiometry::RadiometricModel fitted(radiometry::RadiometricParameters{k, b, 8.0, 14.0, 0.95, {}, {}});
  std::printf("  rectangular fit: K' %.3f (truth 150 against the true response), B' %.2f (truth -150)\n", k,
              b);

  double worst_inside = 0.0, worst_outside = 0.0;
  for (double t = -20.0; t <= 80.0; t += 0.5) {
    const double error = fitted.temperature_from_dn(imager.ideal_dn({t, 1.0, t})) - t;
    if (t >= 30.0 && t <= 50.0) {
      worst_inside = std::max(worst_inside, std::abs(error));
    } else {
      worst_outside = std::max(worst_outside, std::abs(error));
    }
    if (std::fmod(t, 10.0) == 0.0)
      std::printf("  %5.1f C: rectangular-calibration error %+.4f K\n", t, error);
  }
  std::printf("  worst |error|: %.4f K inside 30..50 C, %.4f K over -20..80 C\n", worst_inside,
              worst_outside);
  // Not zero: the calibration is really tested against a different camera...
  EXPECT_GT(worst_inside, 1e-3);
  EXPECT_GT(worst_outside, 0.05);
  // ...but small where it was fitted (the paper reports < 0.2 C), larger when extrapolated.
  EXPECT_LT(worst_inside, 0.2);
  EXPECT_LT(worst_outside, 3.0);
}

}  // namespace
}  // namespace thermolio::sim
