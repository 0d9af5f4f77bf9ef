#include "common/radiometry/BandRadiance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/radiometry/Planck.hpp"

namespace thermolio::radiometry {
namespace {

// Gauss-Legendre on [-1, 1] (nodes symmetric; positive half listed).
constexpr std::array<double, 4> kNodes8 = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                           0.9602898564975363};
constexpr std::array<double, 4> kWeights8 = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                             0.1012285362903763};
constexpr std::array<double, 2> kNodes4 = {0.3399810435848563, 0.8611363115940526};
constexpr std::array<double, 2> kWeights4 = {0.6521451548625461, 0.3478548451374538};
constexpr double kPanelsPerEFold = 48.0;

// Sum over the response of R * B and R * dB/dT (which ones: the flags).
BandRadianceWithDerivative integrate(const SpectralResponse& response, double temperature_k, bool radiance,
                                     bool derivative) {
  if (!std::isfinite(temperature_k) || temperature_k <= 0.0) {
    throw std::invalid_argument("band radiance: temperature must be positive and finite, got " +
                                std::to_string(temperature_k) + " K");
  }
  const auto& w = response.wavelengths_um();
  const auto& r = response.relative_response();
  BandRadianceWithDerivative total;
  auto add_node = [&](double lambda, double weight, double rel) {
    const double x = kC2_um_K / (lambda * temperature_k);
    if (x > 700.0) return;  // underflow: contributes nothing
    const double em1 = std::expm1(x);
    const double l2 = lambda * lambda;
    const double b = kC1L_W_um4_m2_sr / (l2 * l2 * lambda) / em1;
    if (radiance) total.radiance_w_m2_sr += weight * rel * b;
    if (derivative) total.derivative_w_m2_sr_k += weight * rel * b * x / temperature_k * (1.0 + 1.0 / em1);
  };
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    const double a = w[k], b = w[k + 1];
    if (r[k] == 0.0 && r[k + 1] == 0.0) continue;
    const auto response_at = [&](double lambda) { return r[k] + (lambda - a) / (b - a) * (r[k + 1] - r[k]); };
    const double efolds = std::log(b / a);
    if (efolds * kPanelsPerEFold < 1.0) {
      const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
      for (std::size_t n = 0; n < kNodes4.size(); ++n) {
        for (double lambda : {mid - half * kNodes4[n], mid + half * kNodes4[n]}) {
          add_node(lambda, half * kWeights4[n], response_at(lambda));
        }
      }
      continue;
    }
    const int panels = static_cast<int>(std::ceil(kPanelsPerEFold * efolds));
    const double ratio = std::pow(b / a, 1.0 / panels);
    double lo = a;
    for (int p = 0; p < panels; ++p) {
      const double hi = (p + 1 == panels) ? b : lo * ratio;
      const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
      for (std::size_t n = 0; n < kNodes8.size(); ++n) {
        for (double lambda : {mid - half * kNodes8[n], mid + half * kNodes8[n]}) {
          add_node(lambda, half * kWeights8[n], response_at(lambda));
        }
      }
      lo = hi;
    }
  }
  return total;
}

}  // namespace

double band_radiance_w_m2_sr(const SpectralResponse& response, double temperature_k) {
  return integrate(response, temperature_k, true, false).radiance_w_m2_sr;
}

double band_radiance_derivative_w_m2_sr_k(const SpectralResponse& response, double temperature_k) {
  return integrate(response, temperature_k, false, true).derivative_w_m2_sr_k;
}

BandRadianceWithDerivative band_radiance_with_derivative(const SpectralResponse& response,
                                                         double temperature_k) {
  return integrate(response, temperature_k, true, true);
}

}  // namespace thermolio::radiometry
