#include "common/radiometry/Planck.hpp"

#include <cmath>

namespace thermolio::radiometry {
namespace {
// exp(700) is near the largest finite double; beyond it the radiance underflows to zero anyway.
constexpr double kMaxExponent = 700.0;
}  // namespace

double planck_spectral_radiance_w_m2_sr_um(double wavelength_um, double temperature_k) {
  const double x = kC2_um_K / (wavelength_um * temperature_k);
  if (x > kMaxExponent) return 0.0;
  const double l2 = wavelength_um * wavelength_um;
  return kC1L_W_um4_m2_sr / (l2 * l2 * wavelength_um) / std::expm1(x);
}

double planck_spectral_radiance_derivative_w_m2_sr_um_k(double wavelength_um, double temperature_k) {
  const double x = kC2_um_K / (wavelength_um * temperature_k);
  if (x > kMaxExponent) return 0.0;
  const double em1 = std::expm1(x);
  const double l2 = wavelength_um * wavelength_um;
  const double radiance = kC1L_W_um4_m2_sr / (l2 * l2 * wavelength_um) / em1;
  // dB/dT = B * x / T * e^x / (e^x - 1), and e^x / (e^x - 1) = 1 + 1 / (e^x - 1).
  return radiance * x / temperature_k * (1.0 + 1.0 / em1);
}

}  // namespace thermolio::radiometry
