#pragma once
// The radiometric calibration of a thermal camera (paper §3.2): raw DN = gain_k * L(T) + offset_b, where L(T)
// is the band radiance of a blackbody at T over band_min_um..band_max_um, in W/(m^2 sr) — or, when a
// measured relative spectral response is given, over that curve (then the band fields only document it).
#include <vector>

namespace thermolio::radiometry {

struct RadiometricParameters {
  double gain_k = 0;    // DN per W/(m^2 sr)
  double offset_b = 0;  // DN
  double band_min_um = 8.0;
  double band_max_um = 14.0;
  double default_emissivity = 0.95;
  // Optional measured response: knots (wavelength in um, relative response), linear between them, zero
  // outside (SpectralResponse::tabulated). Both empty: the rectangular band.
  std::vector<double> response_wavelengths_um;
  std::vector<double> response_relative;
  bool operator==(const RadiometricParameters&) const = default;
};

}  // namespace thermolio::radiometry
