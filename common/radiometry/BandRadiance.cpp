#include "common/radiometry/BandRadiance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/radiometry/Planck.hpp"

namespace thermolio::radiometry {
namespace {

// 8-point Gauss-Legendre on [-1, 1] (nodes symmetric; positive half listed).
constexpr std::array<double, 4> kNodes = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                          0.9602898564975363};
constexpr std::array<double, 4> kWeights = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                            0.1012285362903763};
constexpr double kPanelsPerEFold = 48.0;

template <typename Spectral>
double integrate(const SpectralResponse& response, double temperature_k, Spectral spectral) {
  if (!std::isfinite(temperature_k) || temperature_k <= 0.0) {
    throw std::invalid_argument("band radiance: temperature must be positive and finite, got " +
                                std::to_string(temperature_k) + " K");
  }
  const auto& w = response.wavelengths_um();
  const auto& r = response.relative_response();
  double total = 0.0;
  for (std::size_t k = 0; k + 1 < w.size(); ++k) {
    const double a = w[k], b = w[k + 1];
    if (r[k] == 0.0 && r[k + 1] == 0.0) continue;
    const int panels = std::max(1, static_cast<int>(std::ceil(kPanelsPerEFold * std::log(b / a))));
    const double ratio = std::pow(b / a, 1.0 / panels);
    double lo = a;
    for (int p = 0; p < panels; ++p) {
      const double hi = (p + 1 == panels) ? b : lo * ratio;
      const double mid = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
      double panel = 0.0;
      for (std::size_t n = 0; n < kNodes.size(); ++n) {
        for (double lambda : {mid - half * kNodes[n], mid + half * kNodes[n]}) {
          const double rel = r[k] + (lambda - a) / (b - a) * (r[k + 1] - r[k]);
          panel += kWeights[n] * rel * spectral(lambda, temperature_k);
        }
      }
      total += half * panel;
      lo = hi;
    }
  }
  return total;
}

}  // namespace

double band_radiance_w_m2_sr(const SpectralResponse& response, double temperature_k) {
  return integrate(response, temperature_k, planck_spectral_radiance_w_m2_sr_um);
}

double band_radiance_derivative_w_m2_sr_k(const SpectralResponse& response, double temperature_k) {
  return integrate(response, temperature_k, planck_spectral_radiance_derivative_w_m2_sr_um_k);
}

}  // namespace thermolio::radiometry
