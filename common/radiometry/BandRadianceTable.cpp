#include "common/radiometry/BandRadianceTable.hpp"

#include <algorithm>

#include "common/radiometry/BandRadiance.hpp"
#include "common/radiometry/Planck.hpp"

namespace thermolio::radiometry {

void BandRadianceTableConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  if (max_temperature_c <= min_temperature_c)
    config::refuse(where, "max_temperature_c", max_temperature_c, "must be above min_temperature_c");
  if ((max_temperature_c - min_temperature_c) / step_k > 1e7)
    config::refuse(where, "step_k", step_k, "gives more than 1e7 nodes over the temperature range");
}

BandRadianceTable::BandRadianceTable(const SpectralResponse& response, const BandRadianceTableConfig& config)
    : response_(response), config_(config) {
  config.validate();
  const double span_k = config.max_temperature_c - config.min_temperature_c;
  if (!std::isfinite(config.step_k) || config.step_k <= 0.0 || span_k / config.step_k > 1e7) {
    throw std::invalid_argument(
        "BandRadianceTableConfig.step_k must be positive and give at most 1e7 nodes, got " +
        std::to_string(config.step_k));
  }
  const std::size_t intervals = static_cast<std::size_t>(std::ceil(span_k / config.step_k - 1e-9));
  radiance_.resize(intervals + 1);
  step_slope_.resize(intervals + 1);
  for (std::size_t i = 0; i <= intervals; ++i) {
    const double t_k = kelvin_from_celsius(config.min_temperature_c + static_cast<double>(i) * config.step_k);
    const auto node = band_radiance_with_derivative(response_, t_k);
    radiance_[i] = node.radiance_w_m2_sr;
    step_slope_[i] = node.derivative_w_m2_sr_k * config.step_k;
  }
  inverse_step_ = 1.0 / config.step_k;
  last_index_ = static_cast<double>(intervals);
  last_interval_ = static_cast<std::int64_t>(intervals);
  max_temperature_c_ = config.min_temperature_c + static_cast<double>(intervals) * config.step_k;
  for (std::size_t i = 1; i < radiance_.size(); ++i) {
    if (!(radiance_[i] > radiance_[i - 1])) {
      // Planck radiance rises with temperature at every wavelength; equal values mean the band sees nothing
      // at these temperatures (e.g. a visible band at -100 C), where no temperature can be read.
      throw std::invalid_argument("BandRadianceTable: band radiance does not increase between " +
                                  std::to_string(config.min_temperature_c + (i - 1) * config.step_k) +
                                  " and " + std::to_string(config.min_temperature_c + i * config.step_k) +
                                  " C; the response is too narrow or too short for this range");
    }
  }
}

void BandRadianceTable::throw_outside(double temperature_c) const {
  throw std::out_of_range("BandRadianceTable: temperature " + std::to_string(temperature_c) +
                          " C is outside the table " + std::to_string(config_.min_temperature_c) + " .. " +
                          std::to_string(max_temperature_c_) + " C");
}

double BandRadianceTable::hermite(std::size_t i, double t) const {
  const double t2 = t * t, t3 = t2 * t;
  return (2 * t3 - 3 * t2 + 1) * radiance_[i] + (t3 - 2 * t2 + t) * step_slope_[i] +
         (-2 * t3 + 3 * t2) * radiance_[i + 1] + (t3 - t2) * step_slope_[i + 1];
}

double BandRadianceTable::hermite_dt(std::size_t i, double t) const {
  const double t2 = t * t;
  return (6 * t2 - 6 * t) * radiance_[i] + (3 * t2 - 4 * t + 1) * step_slope_[i] +
         (-6 * t2 + 6 * t) * radiance_[i + 1] + (3 * t2 - 2 * t) * step_slope_[i + 1];
}

double BandRadianceTable::radiance_derivative_w_m2_sr_k(double temperature_c) const {
  const double position = (temperature_c - config_.min_temperature_c) * inverse_step_;
  if (!(position >= 0.0 && position <= last_index_)) throw_outside(temperature_c);
  std::size_t i = static_cast<std::size_t>(position);
  if (i >= radiance_.size() - 1) i = radiance_.size() - 2;
  return hermite_dt(i, position - static_cast<double>(i)) * inverse_step_;
}

double BandRadianceTable::temperature_c_from_radiance(double radiance) const {
  if (!(radiance >= radiance_.front() && radiance <= radiance_.back())) {
    throw std::out_of_range(
        "BandRadianceTable: radiance " + std::to_string(radiance) + " W/(m^2 sr) is outside the table " +
        std::to_string(radiance_.front()) + " .. " + std::to_string(radiance_.back()) + " (" +
        std::to_string(config_.min_temperature_c) + " .. " + std::to_string(max_temperature_c_) + " C)");
  }
  const auto upper = std::upper_bound(radiance_.begin(), radiance_.end(), radiance);
  std::size_t i = upper == radiance_.end() ? radiance_.size() - 2
                                           : static_cast<std::size_t>(upper - radiance_.begin()) - 1;
  // Newton on the cubic from the linear guess; the Hermite of a monotone convex-ish L(T) is monotone on the
  // interval, and the guess is within a few 1e-3 of the root, so a handful of steps reach rounding.
  double t = (radiance - radiance_[i]) / (radiance_[i + 1] - radiance_[i]);
  for (int iteration = 0; iteration < 8; ++iteration) {
    const double slope = hermite_dt(i, t);
    if (!(slope > 0.0)) break;
    const double step = (hermite(i, t) - radiance) / slope;
    t = std::clamp(t - step, 0.0, 1.0);
    if (std::abs(step) < 1e-15) break;
  }
  return config_.min_temperature_c + (static_cast<double>(i) + t) * config_.step_k;
}

}  // namespace thermolio::radiometry
