#pragma once
// Band radiance L(T) = integral of R(lambda) B(lambda, T) d lambda over a spectral response (paper §3.2), in
// W / (m^2 sr), by Gauss-Legendre quadrature on panels between the response's knots (where R is linear, so
// the integrand is smooth on each), geometrically spaced at about 48 per e-fold of wavelength with 8 nodes
// each; a knot interval narrower than that (a finely tabulated curve) is one panel of 4 nodes, whose error
// there is still ~(width/lambda)^8. Against the exact series form the 8-14 um band agrees to 1e-11 relative
// from -60 to +300 C (tests/unit/common/radiometry). This is the exact, slow path (tens of microseconds for a
// band, ~0.1 ms for a finely tabulated curve); per-pixel work uses BandRadianceTable.
#include "common/radiometry/SpectralResponse.hpp"

namespace thermolio::radiometry {

// Throws std::invalid_argument when temperature_k is not positive and finite.
double band_radiance_w_m2_sr(const SpectralResponse& response, double temperature_k);
// dL/dT in W / (m^2 sr K), by the same quadrature of dB/dT.
double band_radiance_derivative_w_m2_sr_k(const SpectralResponse& response, double temperature_k);

struct BandRadianceWithDerivative {
  double radiance_w_m2_sr = 0;
  double derivative_w_m2_sr_k = 0;
};
// Both at once (one exponential per node): what building a table needs.
BandRadianceWithDerivative band_radiance_with_derivative(const SpectralResponse& response,
                                                         double temperature_k);

}  // namespace thermolio::radiometry
