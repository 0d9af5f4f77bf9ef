#include "sim/thermal/MicrobolometerResponse.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace thermolio::sim {
namespace {

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

void MicrobolometerResponseConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  if (table_max_um <= table_min_um + table_step_um) {
    config::refuse(where, "table_max_um", table_max_um, "must be above table_min_um + table_step_um");
  }
}

radiometry::SpectralResponse microbolometer_response(const MicrobolometerResponseConfig& c) {
  c.validate();
  const auto knots =
      static_cast<std::size_t>(std::floor((c.table_max_um - c.table_min_um) / c.table_step_um + 1e-9)) + 1;
  std::vector<double> wavelengths(knots), response(knots);
  for (std::size_t i = 0; i < knots; ++i) {
    const double lambda = c.table_min_um + static_cast<double>(i) * c.table_step_um;
    const double optics =
        logistic((lambda - c.cut_on_um) / c.cut_on_width_um) *
        logistic((c.cut_off_um - lambda) / c.cut_off_width_um) *
        (1.0 + c.ripple_amplitude * std::sin(2.0 * std::numbers::pi * (lambda - 10.0) / c.ripple_period_um));
    const double s = std::sin(2.0 * std::numbers::pi * c.cavity_gap_um / lambda);
    wavelengths[i] = lambda;
    response[i] = optics * s * s;
  }
  const double peak = *std::max_element(response.begin(), response.end());
  for (double& r : response) r /= peak;
  return radiometry::SpectralResponse::tabulated(std::move(wavelengths), std::move(response));
}

}  // namespace thermolio::sim
