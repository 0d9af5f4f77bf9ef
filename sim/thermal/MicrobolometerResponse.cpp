#include "sim/thermal/MicrobolometerResponse.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace thermolio::sim {
namespace {

void require_positive(double value, const char* field) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw std::invalid_argument(std::string("MicrobolometerResponseConfig.") + field +
                                " must be positive and finite, got " + std::to_string(value));
  }
}

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

radiometry::SpectralResponse microbolometer_response(const MicrobolometerResponseConfig& c) {
  require_positive(c.cut_on_um, "cut_on_um");
  require_positive(c.cut_on_width_um, "cut_on_width_um");
  require_positive(c.cut_off_um, "cut_off_um");
  require_positive(c.cut_off_width_um, "cut_off_width_um");
  require_positive(c.ripple_period_um, "ripple_period_um");
  require_positive(c.cavity_gap_um, "cavity_gap_um");
  require_positive(c.table_min_um, "table_min_um");
  require_positive(c.table_step_um, "table_step_um");
  if (!std::isfinite(c.ripple_amplitude) || c.ripple_amplitude < 0.0 || c.ripple_amplitude >= 1.0) {
    throw std::invalid_argument("MicrobolometerResponseConfig.ripple_amplitude must be in [0, 1), got " +
                                std::to_string(c.ripple_amplitude));
  }
  if (!std::isfinite(c.table_max_um) || c.table_max_um <= c.table_min_um + c.table_step_um) {
    throw std::invalid_argument(
        "MicrobolometerResponseConfig.table_max_um must be above table_min_um + "
        "table_step_um, got " +
        std::to_string(c.table_max_um));
  }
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
