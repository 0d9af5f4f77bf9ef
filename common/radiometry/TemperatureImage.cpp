#include "common/radiometry/TemperatureImage.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace thermolio::radiometry {

TemperatureImage temperature_image(std::span<const uint16_t> dn, int width_px, int height_px,
                                   const RadiometricModel& model, const SurfaceCorrection& correction) {
  if (width_px < 0 || height_px < 0 ||
      dn.size() != static_cast<std::size_t>(width_px) * static_cast<std::size_t>(height_px)) {
    throw std::invalid_argument("temperature_image: " + std::to_string(dn.size()) + " DN values for " +
                                std::to_string(width_px) + " x " + std::to_string(height_px) + " px");
  }
  const double eps = correction.emissivity, reflected_c = correction.reflected_temperature_c;
  if (!(eps > 0.0 && eps <= 1.0)) {
    throw std::invalid_argument("temperature_image: emissivity " + std::to_string(eps) +
                                " is outside (0, 1]");
  }
  TemperatureImage out;
  out.width_px = width_px;
  out.height_px = height_px;
  if (dn.empty()) return out;
  // The DN of a surface at the table's middle temperature: an unconvertible DN below it is too cold for the
  // table, above it too hot (DN grows with radiance, gain_k > 0). Throws for a reflected temperature
  // outside the table.
  const BandRadianceTable& table = model.table();
  const double middle_dn =
      model.dn_from_scene(0.5 * (table.min_temperature_c() + table.max_temperature_c()), eps, reflected_c);
  const auto [lowest, highest] = std::minmax_element(dn.begin(), dn.end());
  const uint16_t first = *lowest;
  std::vector<float> by_dn(static_cast<std::size_t>(*highest - first) + 1);
  for (std::size_t i = 0; i < by_dn.size(); ++i) {
    const double value = first + static_cast<double>(i);
    try {
      by_dn[i] = static_cast<float>(model.object_temperature_from_dn(value, eps, reflected_c));
    } catch (const std::out_of_range&) {
      by_dn[i] = value < middle_dn ? -std::numeric_limits<float>::infinity()
                                   : std::numeric_limits<float>::infinity();
    }
  }
  out.temperature_c.resize(dn.size());
  std::transform(dn.begin(), dn.end(), out.temperature_c.begin(),
                 [&](uint16_t v) { return by_dn[v - first]; });
  return out;
}

}  // namespace thermolio::radiometry
