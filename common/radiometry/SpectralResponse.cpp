#include "common/radiometry/SpectralResponse.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::radiometry {

SpectralResponse::SpectralResponse(std::vector<double> wavelengths_um, std::vector<double> response)
    : wavelengths_um_(std::move(wavelengths_um)), response_(std::move(response)) {}

SpectralResponse SpectralResponse::rectangular(double min_um, double max_um) {
  if (!std::isfinite(min_um) || min_um <= 0.0) {
    throw std::invalid_argument("SpectralResponse::rectangular: min_um must be positive and finite, got " +
                                std::to_string(min_um));
  }
  if (!std::isfinite(max_um) || max_um <= min_um) {
    throw std::invalid_argument("SpectralResponse::rectangular: max_um must be finite and above min_um (" +
                                std::to_string(min_um) + "), got " + std::to_string(max_um));
  }
  return SpectralResponse({min_um, max_um}, {1.0, 1.0});
}

SpectralResponse SpectralResponse::tabulated(std::vector<double> wavelengths_um,
                                             std::vector<double> relative_response) {
  if (wavelengths_um.size() != relative_response.size()) {
    throw std::invalid_argument("SpectralResponse::tabulated: " + std::to_string(wavelengths_um.size()) +
                                " wavelengths but " + std::to_string(relative_response.size()) +
                                " responses");
  }
  if (wavelengths_um.size() < 2) {
    throw std::invalid_argument("SpectralResponse::tabulated: needs at least 2 knots, got " +
                                std::to_string(wavelengths_um.size()));
  }
  for (std::size_t i = 0; i < wavelengths_um.size(); ++i) {
    const double w = wavelengths_um[i];
    if (!std::isfinite(w) || w <= 0.0 || (i > 0 && w <= wavelengths_um[i - 1])) {
      throw std::invalid_argument("SpectralResponse::tabulated: wavelength " + std::to_string(i) + " (" +
                                  std::to_string(w) +
                                  " um) must be positive, finite and above the previous one");
    }
    if (!std::isfinite(relative_response[i]) || relative_response[i] < 0.0) {
      throw std::invalid_argument("SpectralResponse::tabulated: response " + std::to_string(i) + " (" +
                                  std::to_string(relative_response[i]) + ") must be >= 0 and finite");
    }
  }
  if (std::all_of(relative_response.begin(), relative_response.end(), [](double r) { return r == 0.0; })) {
    throw std::invalid_argument("SpectralResponse::tabulated: every response is zero");
  }
  return SpectralResponse(std::move(wavelengths_um), std::move(relative_response));
}

double SpectralResponse::response_at(double wavelength_um) const {
  if (!(wavelength_um >= wavelengths_um_.front() && wavelength_um <= wavelengths_um_.back())) return 0.0;
  const auto upper = std::upper_bound(wavelengths_um_.begin(), wavelengths_um_.end(), wavelength_um);
  if (upper == wavelengths_um_.end()) return response_.back();
  const std::size_t i = static_cast<std::size_t>(upper - wavelengths_um_.begin()) - 1;
  const double t = (wavelength_um - wavelengths_um_[i]) / (wavelengths_um_[i + 1] - wavelengths_um_[i]);
  return response_[i] + t * (response_[i + 1] - response_[i]);
}

}  // namespace thermolio::radiometry
