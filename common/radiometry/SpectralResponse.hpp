#pragma once
// A camera's relative spectral response R(lambda): a rectangular band (the calibration's assumption,
// paper §3.2: 8-14 um) or a tabulated curve, linearly interpolated between its knots and zero outside them.
// A rectangular band is the two-knot curve {min: 1, max: 1}.
#include <vector>

namespace thermolio::radiometry {

class SpectralResponse {
 public:
  // Throws std::invalid_argument when min_um is not positive and finite or max_um <= min_um.
  static SpectralResponse rectangular(double min_um, double max_um);
  // Throws std::invalid_argument naming the knot when there are fewer than 2 knots, the sizes differ, the
  // wavelengths are not positive, finite and strictly increasing, a response is negative or not finite, or
  // every response is zero.
  static SpectralResponse tabulated(std::vector<double> wavelengths_um,
                                    std::vector<double> relative_response);

  // R(lambda): linear between knots, zero outside [min_wavelength_um, max_wavelength_um].
  double response_at(double wavelength_um) const;
  double min_wavelength_um() const { return wavelengths_um_.front(); }
  double max_wavelength_um() const { return wavelengths_um_.back(); }
  const std::vector<double>& wavelengths_um() const { return wavelengths_um_; }
  const std::vector<double>& relative_response() const { return response_; }

 private:
  SpectralResponse(std::vector<double> wavelengths_um, std::vector<double> response);
  std::vector<double> wavelengths_um_;
  std::vector<double> response_;
};

}  // namespace thermolio::radiometry
