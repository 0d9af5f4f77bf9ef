#include "common/fusion/FusionConfig.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::fusion {

namespace {

void require(bool ok, const char* field, const std::string& rule, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("FusionConfig.") + field + " must be " + rule + ", got " +
                                std::to_string(value));
  }
}

bool finite(double v) { return std::isfinite(v); }

}  // namespace

void FusionConfig::validate() const {
  require(finite(window_s) && window_s > 0 && window_s <= 1.0, "window_s", "in (0, 1] s", window_s);
  require(zbuffer_cell_px >= 1 && zbuffer_cell_px <= 64, "zbuffer_cell_px", "in 1 .. 64", zbuffer_cell_px);
  require(zbuffer_dilate_cells >= 0 && zbuffer_dilate_cells <= 8, "zbuffer_dilate_cells", "in 0 .. 8",
          zbuffer_dilate_cells);
  require(finite(occlusion_tolerance_m) && occlusion_tolerance_m >= 0 && occlusion_tolerance_m <= 5,
          "occlusion_tolerance_m", "in [0, 5] m", occlusion_tolerance_m);
  require(finite(occlusion_tolerance_relative) && occlusion_tolerance_relative >= 0 &&
              occlusion_tolerance_relative <= 1,
          "occlusion_tolerance_relative", "in [0, 1]", occlusion_tolerance_relative);
  require(edge_guard_px >= 0 && edge_guard_px <= 8, "edge_guard_px", "in 0 .. 8 px", edge_guard_px);
  require(finite(edge_guard_step_k) && edge_guard_step_k > 0, "edge_guard_step_k", "> 0 K", edge_guard_step_k);
  require(finite(sky_temperature_c) && sky_temperature_c > -100 && sky_temperature_c < 300, "sky_temperature_c",
          "in (-100, 300) degC", sky_temperature_c);
  require(finite(emissivity) && emissivity > 0 && emissivity <= 1, "emissivity", "in (0, 1]", emissivity);
  require(finite(reflected_temperature_c) && reflected_temperature_c > -100 && reflected_temperature_c < 300,
          "reflected_temperature_c", "in (-100, 300) degC", reflected_temperature_c);
  require(finite(min_range_m) && min_range_m >= 0, "min_range_m", ">= 0", min_range_m);
  require(finite(max_range_m) && max_range_m > min_range_m, "max_range_m", "> min_range_m", max_range_m);
  require(finite(max_incidence_deg) && max_incidence_deg > 0 && max_incidence_deg <= 90, "max_incidence_deg",
          "in (0, 90] deg", max_incidence_deg);
  require(finite(border_margin_px) && border_margin_px >= 0 && border_margin_px < 100, "border_margin_px",
          "in [0, 100) px", border_margin_px);
  require(finite(blur_rate_scale_rad_s) && blur_rate_scale_rad_s > 0, "blur_rate_scale_rad_s", "> 0",
          blur_rate_scale_rad_s);
  require(finite(normal_voxel_m) && normal_voxel_m >= 0.02 && normal_voxel_m <= 5, "normal_voxel_m",
          "in [0.02, 5] m", normal_voxel_m);
  require(finite(voxel_size_m) && voxel_size_m >= 0.001 && voxel_size_m <= 1, "voxel_size_m",
          "in [0.001, 1] m", voxel_size_m);
  require(finite(stationary_voxel_size_m) && stationary_voxel_size_m >= 0.001 &&
              stationary_voxel_size_m <= voxel_size_m,
          "stationary_voxel_size_m", "in [0.001, voxel_size_m] m", stationary_voxel_size_m);
  require(finite(tile_size_m) && tile_size_m >= 0.5 && tile_size_m <= 100 &&
              tile_size_m / voxel_size_m <= 65536 && tile_size_m / stationary_voxel_size_m <= 65536 * 16,
          "tile_size_m", "in [0.5, 100] m and at most 65536 voxels across", tile_size_m);
  require(max_voxels >= 1000, "max_voxels", ">= 1000", double(max_voxels));
}

}  // namespace thermolio::fusion
