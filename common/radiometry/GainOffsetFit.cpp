#include "common/radiometry/GainOffsetFit.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/radiometry/BandRadiance.hpp"
#include "common/radiometry/Planck.hpp"

namespace thermolio::radiometry {

GainOffsetFit fit_gain_offset(const std::vector<CalibrationPoint>& points, const SpectralResponse& response) {
  if (points.size() < 2) {
    throw std::invalid_argument("fit_gain_offset: needs at least 2 set points, got " + std::to_string(points.size()));
  }
  GainOffsetFit fit;
  fit.radiance_w_m2_sr.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const CalibrationPoint& p = points[i];
    if (!std::isfinite(p.temperature_c) || !std::isfinite(p.dn) || p.temperature_c <= -273.15) {
      throw std::invalid_argument("fit_gain_offset: point " + std::to_string(i) + " (" +
                                  std::to_string(p.temperature_c) + " C, " + std::to_string(p.dn) +
                                  " DN) is not a finite temperature above 0 K and a finite DN");
    }
    fit.radiance_w_m2_sr.push_back(band_radiance_w_m2_sr(response, kelvin_from_celsius(p.temperature_c)));
  }
  // Centred sums: the radiances are ~10..60 W/(m^2 sr) with small spread, so the raw normal equations lose
  // digits; centring keeps the slope exact to rounding.
  const double n = double(points.size());
  double mean_l = 0, mean_dn = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    mean_l += fit.radiance_w_m2_sr[i] / n;
    mean_dn += points[i].dn / n;
  }
  double sll = 0, sld = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double dl = fit.radiance_w_m2_sr[i] - mean_l;
    sll += dl * dl;
    sld += dl * (points[i].dn - mean_dn);
  }
  if (!(sll > 0)) throw std::invalid_argument("fit_gain_offset: all set points have the same temperature");
  fit.gain_k = sld / sll;
  if (!(fit.gain_k > 0)) {
    throw std::invalid_argument("fit_gain_offset: the DN does not rise with the temperature (fitted gain " +
                                std::to_string(fit.gain_k) + " DN per W/(m^2 sr))");
  }
  fit.offset_b = mean_dn - fit.gain_k * mean_l;
  double sum_sq = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double r = points[i].dn - (fit.gain_k * fit.radiance_w_m2_sr[i] + fit.offset_b);
    fit.residual_dn.push_back(r);
    sum_sq += r * r;
    // Temperature error of the fitted model at this point: the temperature it reads from the measured DN
    // (Newton on K L(T) + B = DN from the reference temperature, a few mK away) minus the reference.
    double t_k = kelvin_from_celsius(points[i].temperature_c);
    for (int it = 0; it < 8; ++it) {
      const double f = fit.gain_k * band_radiance_w_m2_sr(response, t_k) + fit.offset_b - points[i].dn;
      const double step = f / (fit.gain_k * band_radiance_derivative_w_m2_sr_k(response, t_k));
      t_k -= step;
      if (std::abs(step) < 1e-9) break;
    }
    const double residual_k = t_k - kelvin_from_celsius(points[i].temperature_c);
    fit.residual_k.push_back(residual_k);
    fit.max_abs_residual_k = std::max(fit.max_abs_residual_k, std::abs(residual_k));
  }
  fit.rms_residual_dn = std::sqrt(sum_sq / n);
  return fit;
}

}  // namespace thermolio::radiometry
