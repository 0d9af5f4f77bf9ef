#include "common/calib/radiometric/TruthComparison.hpp"

#include <cmath>
#include <stdexcept>

#include "common/radiometry/RadiometricModel.hpp"

namespace thermolio::calib {

TruthComparison compare_with_truth(const radiometry::RadiometricParameters& fitted,
                                   const std::function<double(double)>& truth_dn, double from_c, double to_c,
                                   double step_c, const std::string& label) {
  if (!(step_c > 0.0) || !(to_c >= from_c) || !std::isfinite(from_c) || !std::isfinite(to_c) ||
      (to_c - from_c) / step_c > 1e6) {
    throw std::invalid_argument("compare_with_truth: bad range " + std::to_string(from_c) + ".." + std::to_string(to_c) +
                                " C step " + std::to_string(step_c));
  }
  const radiometry::RadiometricModel model(fitted);
  TruthComparison c;
  c.curve.label = label;
  const auto n = static_cast<int>(std::floor((to_c - from_c) / step_c + 1e-9));
  for (int i = 0; i <= n; ++i) {
    const double t = from_c + i * step_c;
    const double error = model.temperature_from_dn(truth_dn(t)) - t;
    c.curve.temperature_c.push_back(t);
    c.curve.error_c.push_back(error);
    if (std::abs(error) > c.max_abs_error_c) c.max_abs_error_c = std::abs(error), c.temperature_of_max_c = t;
  }
  return c;
}

}  // namespace thermolio::calib
