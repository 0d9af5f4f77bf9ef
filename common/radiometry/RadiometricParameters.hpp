#pragma once
// The radiometric calibration of a thermal camera (paper §3.2): raw DN = gain_k * L(T) + offset_b, where L(T)
// is the band radiance of a blackbody at T over band_min_um..band_max_um, in W/(m^2 sr) — or, when a
// measured relative spectral response is given, over that curve (then the band fields only document it).
// Its keys (the rig file's camera.radiometry, common/rig/README.md) are declared with the fields.
#include <vector>

#include "common/config/Key.hpp"

namespace thermolio::radiometry {

struct RadiometricParameters {
  double gain_k = config::key(&gain_k, "gain_k", 0.0, "Gain K, DN per W/(m^2 sr)", config::required);
  double offset_b = config::key(&offset_b, "offset_b", 0.0, "Offset B, DN", config::required);
  double band_min_um = config::key(&band_min_um, "band_min_um", 8.0, "Lower edge of the band, um");
  double band_max_um = config::key(&band_max_um, "band_max_um", 14.0, "Upper edge of the band, um");
  double default_emissivity =
      config::key(&default_emissivity, "default_emissivity", 0.95, "Emissivity where none is known, (0, 1]");
  // Optional measured response: knots (wavelength in um, relative response), linear between them, zero
  // outside (SpectralResponse::tabulated). Both empty: the rectangular band.
  std::vector<double> response_wavelengths_um =
      config::key(&response_wavelengths_um, "spectral_response.wavelength_um", {},
                  "Knots of the measured response, increasing, um", config::required);
  std::vector<double> response_relative = config::key(&response_relative, "spectral_response.relative", {},
                                                      "Relative response at each knot", config::required);
  bool operator==(const RadiometricParameters&) const = default;
};

}  // namespace thermolio::radiometry
