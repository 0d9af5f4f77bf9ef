#include "sim/app/BlackbodyCamera.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::sim {
namespace {

BlackbodyRigConfig rig_config(const BlackbodyOptions& o, const ThermalImagerConfig& imager, double period_s) {
  o.validate();
  if (!(period_s > 0.0 && std::isfinite(period_s)))
    throw std::invalid_argument("blackbody camera: the frame period must be positive (--thermal-rate-hz > 0)");
  BlackbodyRigConfig c;
  c.imager = imager;
  c.source_emissivity = o.source_emissivity;
  c.ambient_temperature_c = o.ambient_temperature_c;
  c.time_constant_s = o.time_constant_s;
  // One frame per dwell() call: the camera steps the bench frame by frame.
  c.frame_interval_s = period_s;
  c.dwell_s = period_s;
  return c;
}

}  // namespace

BlackbodyCamera::BlackbodyCamera(const BlackbodyOptions& options, const ThermalImagerConfig& imager,
                                 double frame_period_s)
    : options_(options), period_s_(frame_period_s), rig_(rig_config(options, imager, frame_period_s)) {
  for (double t : options_.set_points_c) {
    const auto& table = imager.table;
    if (t < table.min_temperature_c || t > table.max_temperature_c) {
      throw std::invalid_argument("--blackbody-set-points: " + std::to_string(t) + " C is outside the imager's range " +
                                  std::to_string(table.min_temperature_c) + ".." +
                                  std::to_string(table.max_temperature_c) + " C");
    }
  }
}

void BlackbodyCamera::render(double t_s, std::span<std::uint16_t> pixels) {
  if (!(t_s >= 0.0 && std::isfinite(t_s)))
    throw std::invalid_argument("BlackbodyCamera::render: time " + std::to_string(t_s) + " s is not >= 0");
  if (pixels.size() != rig_.imager().pixel_count()) {
    throw std::invalid_argument("BlackbodyCamera::render: " + std::to_string(pixels.size()) + " pixels, the camera has " +
                                std::to_string(rig_.imager().pixel_count()));
  }
  // Run time of the next frame the rig makes = rig time now (its clock is one period ahead).
  while (last_.empty() || rig_.time_s() <= t_s + 0.5 * period_s_) {
    const double step_start_s = std::max(0.0, rig_.time_s() - period_s_);
    BlackbodyDwell d = rig_.dwell(blackbody_set_point_at(options_, step_start_s));
    last_ = std::move(d.frames.back());
  }
  std::copy_n(last_.ptr<std::uint16_t>(), pixels.size(), pixels.begin());
}

}  // namespace thermolio::sim
