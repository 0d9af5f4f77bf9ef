#include "daemon/fusion/FusionConfigKeys.hpp"

namespace thermolio::daemon {

FusionIntegerKeys FusionIntegerKeys::of(const fusion::FusionConfig& c) {
  FusionIntegerKeys n;
  n.zbuffer_cell_px = c.zbuffer_cell_px;
  n.zbuffer_dilate_cells = c.zbuffer_dilate_cells;
  n.edge_guard_px = c.edge_guard_px;
  n.max_voxels = static_cast<int64_t>(c.max_voxels);
  return n;
}

void FusionIntegerKeys::write(fusion::FusionConfig& c) const {
  // The schema's ranges keep every value inside the field's type.
  c.zbuffer_cell_px = static_cast<int>(zbuffer_cell_px);
  c.zbuffer_dilate_cells = static_cast<int>(zbuffer_dilate_cells);
  c.edge_guard_px = static_cast<int>(edge_guard_px);
  c.max_voxels = static_cast<std::size_t>(max_voxels);
}

void add_fusion_config_keys(config::ConfigSchema& s, fusion::FusionConfig& c, FusionIntegerKeys& n) {
  // The ranges are FusionConfig::validate()'s per-field ones; its cross-field rules are checked after
  // loading.
  // ---- painting (common/fusion/FrameFusion.hpp)
  s.add_double(
      "fusion.window_s", &c.window_s, 1e-3, 1.0,
      "A thermal frame paints the LiDAR points measured within +-window_s/2 of its exposure, seconds (0.1 "
      "at 50 Hz: ~5 observations per point)");
  s.add_int("fusion.zbuffer_cell_px", &n.zbuffer_cell_px, 1, 64,
            "Occlusion z-buffer cell, pixels: the projected points are sparse, so the nearest depth is kept "
            "per cell");
  s.add_int("fusion.zbuffer_dilate_cells", &n.zbuffer_dilate_cells, 0, 8,
            "The nearest depth over (2n+1)^2 cells decides visibility: conservative at silhouettes (0: own "
            "cell only)");
  s.add_double("fusion.occlusion_tolerance_m", &c.occlusion_tolerance_m, 0.0, 5.0,
               "A point is visible when its depth <= the nearest depth + this (m) + "
               "occlusion_tolerance_relative x depth");
  s.add_double(
      "fusion.occlusion_tolerance_relative", &c.occlusion_tolerance_relative, 0.0, 1.0,
      "Depth-proportional part of the occlusion tolerance (0 .. 1): surfaces seen at an angle within a cell");
  s.add_int("fusion.edge_guard_px", &n.edge_guard_px, 0, 8,
            "Mixed pixels: a point whose image neighbourhood of this radius (px) steps by more than "
            "edge_guard_step_k is not painted from that frame (sky behind an edge); 0: off");
  s.add_double("fusion.edge_guard_step_k", &c.edge_guard_step_k, 1e-3, 1e3,
               "Largest step of the image within edge_guard_px of a painted point, kelvin (defects and cracks "
               "step by a few K, the sky behind an edge by 10-20 K)");
  s.add_double("fusion.emissivity", &c.emissivity, 1e-3, 1.0,
               "Emissivity of surfaces whose material is unknown, (0, 1] (concrete 0.94, brick 0.93)");
  s.add_double("fusion.reflected_temperature_c", &c.reflected_temperature_c, -99.0, 299.0,
               "Apparent temperature of the surroundings the surfaces reflect, degC");
  s.add_bool("fusion.reflect_sky_on_upward_surfaces", &c.reflect_sky_on_upward_surfaces,
             "Surfaces facing up (normal within 60 deg of vertical: roads, decks) reflect the sky: corrected "
             "with sky_temperature_c instead of reflected_temperature_c");
  s.add_double("fusion.sky_temperature_c", &c.sky_temperature_c, -99.0, 299.0,
               "Apparent temperature of the sky (a clear sky is 10-20 K below the air), degC; used with "
               "reflect_sky_on_upward_surfaces");
  s.add_double("fusion.min_range_m", &c.min_range_m, 0.0, 1e4,
               "Points closer to the camera than this (m) receive no temperature (the rig, the operator)");
  s.add_double(
      "fusion.max_range_m", &c.max_range_m, 1e-3, 1e5,
      "Points farther from the camera than this (m) receive no temperature; above fusion.min_range_m");
  s.add_double("fusion.max_incidence_deg", &c.max_incidence_deg, 1e-3, 90.0,
               "Views at more than this angle from the surface normal are rejected, degrees");
  s.add_double("fusion.border_margin_px", &c.border_margin_px, 0.0, 99.0,
               "Pixels this close to the image border are rejected; the weight ramps up over the next 4x "
               "this, pixels");
  s.add_double("fusion.blur_rate_scale_rad_s", &c.blur_rate_scale_rad_s, 1e-6, 1e3,
               "Motion blur weight 1 / (1 + (|omega| / this)^2): the angular rate (rad/s) that halves an "
               "observation's weight");
  s.add_double("fusion.normal_voxel_m", &c.normal_voxel_m, 0.02, 5.0,
               "Support of the per-point surface normal (a plane fit per voxel of this size, m) for the "
               "incidence angle");
  // ---- thermal voxel map (common/fusion/ThermalVoxelMap.hpp)
  s.add_double("fusion.voxel_size_m", &c.voxel_size_m, 0.001, 1.0, "Voxel edge of the thermal map, metres");
  s.add_double(
      "fusion.stationary_voxel_size_m", &c.stationary_voxel_size_m, 0.001, 1.0,
      "Finer voxel edge (m) while the LIO reports the rig stationary (fixed-view dense mode); at most "
      "fusion.voxel_size_m");
  s.add_double("fusion.tile_size_m", &c.tile_size_m, 0.5, 100.0,
               "Edge of the cubic tiles the map is cut into for thermolio/map_tile, metres");
  s.add_int(
      "fusion.max_voxels", &n.max_voxels, 1000, 2'000'000'000,
      "Bounded memory: beyond this many voxels new voxels are refused (counted, logged); existing ones keep "
      "being updated (30 M is ~2 GB)");
}

}  // namespace thermolio::daemon
