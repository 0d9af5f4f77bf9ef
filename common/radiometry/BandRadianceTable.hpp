#pragma once
// L(T) of one spectral response, precomputed on a uniform temperature grid so that a pixel costs a few
// multiplications instead of a quadrature (the imager converts 50 x 327 680 pixels a second). Values and
// slopes at the nodes come from the exact quadrature; between nodes a cubic Hermite interpolates, whose
// error with the default 0.25 K step is ~1e-11 W/(m^2 sr) (< 1e-9 K), far below any NETD.
// The inverse (temperature from radiance) locates the interval by bisection on the monotone node values and
// solves the same Hermite cubic by Newton, so inverse(forward(T)) == T to rounding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/config/Key.hpp"
#include "common/radiometry/Planck.hpp"
#include "common/radiometry/SpectralResponse.hpp"

namespace thermolio::radiometry {

struct BandRadianceTableConfig {
  // The range covers a clear night sky (about -60 C effective in the LWIR) to hot machinery.
  double min_temperature_c =
      config::key(&min_temperature_c, "min_temperature_c", -100.0,
                  {"> -273.15 (above 0 K)", [](const double& t_c) { return kelvin_from_celsius(t_c) > 0.0; }},
                  "Lowest temperature of the L(T) table, degC (scenes colder than this are refused)");
  double max_temperature_c =
      config::key(&max_temperature_c, "max_temperature_c", 300.0,
                  "Highest temperature of the L(T) table, degC; above min_temperature_c");
  double step_k = config::key(&step_k, "step_k", 0.25, config::positive,
                              "Spacing of the table's nodes, kelvin (at most 1e7 nodes over the range)");

  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>.
  void validate(const std::string& where = "BandRadianceTableConfig") const;
};

class BandRadianceTable {
 public:
  // Throws std::invalid_argument naming the field when the range is empty, starts at or below 0 K, is not
  // finite, or the step is not positive (or gives more than 10 million nodes).
  explicit BandRadianceTable(const SpectralResponse& response, const BandRadianceTableConfig& config = {});

  const BandRadianceTableConfig& config() const { return config_; }
  const SpectralResponse& response() const { return response_; }
  double min_temperature_c() const { return config_.min_temperature_c; }
  double max_temperature_c() const { return max_temperature_c_; }
  double min_radiance_w_m2_sr() const { return radiance_.front(); }
  double max_radiance_w_m2_sr() const { return radiance_.back(); }

  // L(T) in W/(m^2 sr). Throws std::out_of_range naming the value and the range when temperature_c is not
  // inside [min_temperature_c, max_temperature_c].
  double radiance_w_m2_sr(double temperature_c) const {
    const double position = (temperature_c - config_.min_temperature_c) * inverse_step_;
    if (!(position >= 0.0 && position <= last_index_)) throw_outside(temperature_c);
    // Signed conversion: double -> uint64 is a slow sequence on x86-64.
    std::int64_t i = static_cast<std::int64_t>(position);
    if (i >= last_interval_) i = last_interval_ - 1;
    const double t = position - static_cast<double>(i);
    // Cubic Hermite basis.
    const double t2 = t * t, t3 = t2 * t;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    const double* l = radiance_.data() + i;
    const double* d = step_slope_.data() + i;
    return h00 * l[0] + h10 * d[0] + h01 * l[1] + h11 * d[1];
  }
  // dL/dT in W/(m^2 sr K) (derivative of the same interpolant). Same range rule.
  double radiance_derivative_w_m2_sr_k(double temperature_c) const;
  // Inverse of radiance_w_m2_sr. Throws std::out_of_range naming the value when the radiance is outside the
  // table's range (or not finite).
  double temperature_c_from_radiance(double radiance_w_m2_sr) const;

 private:
  [[noreturn]] void throw_outside(double temperature_c) const;
  // Hermite on interval i at fraction t, and its derivative with respect to t.
  double hermite(std::size_t i, double t) const;
  double hermite_dt(std::size_t i, double t) const;

  SpectralResponse response_;
  BandRadianceTableConfig config_;
  double inverse_step_ = 0;
  double last_index_ = 0;
  std::int64_t last_interval_ = 0;  // number of intervals
  double max_temperature_c_ = 0;
  std::vector<double> radiance_;    // L at node i
  std::vector<double> step_slope_;  // dL/dT at node i times the step (Hermite tangent)
};

}  // namespace thermolio::radiometry
