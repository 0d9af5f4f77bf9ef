#pragma once
// A thermal frame in degrees Celsius: every pixel's DN through a RadiometricModel, corrected for one
// emissivity and reflected temperature for the whole image (RadiometricModel::object_temperature_from_dn),
// as the fusion corrects a point without a normal. What a preview or a measurement over the image reads.
#include <cstdint>
#include <span>
#include <vector>

#include "common/radiometry/RadiometricModel.hpp"

namespace thermolio::radiometry {

struct TemperatureImage {
  int width_px = 0;
  int height_px = 0;
  // Row-major, width_px * height_px. A DN the model cannot convert (its radiance is outside the model's
  // table: a saturated or dead pixel) is -infinity when colder than the table's middle, +infinity when
  // hotter, so a reader can tell both apart from a measured value (std::isfinite).
  std::vector<float> temperature_c;
};

// The surface correction applied to every pixel.
struct SurfaceCorrection {
  double emissivity = 1.0;                // (0, 1]; 1: blackbody (apparent) temperature
  double reflected_temperature_c = 20.0;  // what the surfaces reflect, degC (unused when emissivity is 1)
};

// Converts `dn` (row-major, width_px * height_px values). Each distinct DN of the frame goes through the
// model once (a table over the frame's DN span), so the cost is the image's size plus its DN span.
// Throws std::invalid_argument when the size does not match dn.size() or the emissivity is outside (0, 1],
// std::out_of_range when the reflected temperature is outside the model's table.
TemperatureImage temperature_image(std::span<const uint16_t> dn, int width_px, int height_px,
                                   const RadiometricModel& model, const SurfaceCorrection& correction);

}  // namespace thermolio::radiometry
