#pragma once
// Band radiance L(T) = integral of R(lambda) B(lambda, T) d lambda over a spectral response (paper §3.2), in
// W / (m^2 sr), by Gauss-Legendre quadrature: 8 nodes per panel, panels between the response's knots (where
// R is linear, so the integrand is smooth on each), geometrically spaced at about 48 per e-fold of
// wavelength. Relative error below 1e-12 for any band between 0.1 um and 1 mm. This is the exact, slow
// path (~0.1 ms for a band); per-pixel work uses BandRadianceTable.
#include "common/radiometry/SpectralResponse.hpp"

namespace thermolio::radiometry {

// Throws std::invalid_argument when temperature_k is not positive and finite.
double band_radiance_w_m2_sr(const SpectralResponse& response, double temperature_k);
// dL/dT in W / (m^2 sr K), by the same quadrature of dB/dT.
double band_radiance_derivative_w_m2_sr_k(const SpectralResponse& response, double temperature_k);

}  // namespace thermolio::radiometry
