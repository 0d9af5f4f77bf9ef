#include "common/render/RenderConfig.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace thermolio::render {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

void require(bool ok, const char* field, const std::string& rule, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("RenderConfig.") + field + " must be " + rule + ", got " +
                                number(value));
  }
}

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

void RenderConfig::validate() const {
  require(width_px >= 64 && width_px <= 16384, "width_px", "in 64 .. 16384", width_px);
  require(height_px >= 64 && height_px <= 16384, "height_px", "in 64 .. 16384", height_px);
  require(std::isfinite(azimuth_deg), "azimuth_deg", "finite", azimuth_deg);
  require(std::isfinite(elevation_deg) && std::abs(elevation_deg) <= 90, "elevation_deg", "in [-90, 90] deg",
          elevation_deg);
  require(std::isfinite(vertical_fov_deg) && vertical_fov_deg >= 1 && vertical_fov_deg <= 150,
          "vertical_fov_deg", "in [1, 150] deg", vertical_fov_deg);
  require(std::isfinite(point_size_px) && point_size_px >= 0 && point_size_px <= 256, "point_size_px",
          "in [0, 256] px (0: automatic)", point_size_px);
  require(std::isfinite(splat_scale) && splat_scale > 0 && splat_scale <= 10, "splat_scale", "in (0, 10]",
          splat_scale);
  require(std::isfinite(max_splat_px) && max_splat_px >= 1 && max_splat_px <= 256, "max_splat_px",
          "in [1, 256] px", max_splat_px);
  require(std::isfinite(eye_dome_strength) && eye_dome_strength >= 0 && eye_dome_strength <= 10,
          "eye_dome_strength", "in [0, 10]", eye_dome_strength);
  require(finite(up) && up.norm() > 1e-9, "up", "a finite non-zero vector (norm)", up.norm());
  if (eye_m) require(finite(*eye_m), "eye_m", "finite (norm)", eye_m->norm());
  if (target_m) require(finite(*target_m), "target_m", "finite (norm)", target_m->norm());
  if (eye_m && target_m) {
    require((*eye_m - *target_m).norm() > 1e-6, "eye_m", "away from target_m (distance m)",
            (*eye_m - *target_m).norm());
  }
  if (range) {
    require(std::isfinite(range->min_c) && std::isfinite(range->max_c) && range->max_c > range->min_c,
            "range.max_c", "finite and > range.min_c (" + number(range->min_c) + ")", range->max_c);
  }
}

}  // namespace thermolio::render
