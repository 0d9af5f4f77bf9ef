#pragma once
// Settings of the thermal-LiDAR fusion (paper §3.1, §3.4): how a thermal frame paints LiDAR points, which
// observations count and how much, and the thermal voxel map they build. One struct for the whole stage;
// every field is a `fusion.*` key of the daemon, declared here (common/config/Key.hpp); units in the names.
#include <cstddef>
#include <string>

#include "common/config/Key.hpp"

namespace thermolio::fusion {

struct FusionConfig {
  // --- painting -------------------------------------------------------------------------------------
  // A frame paints the points measured within +-window_s/2 of its exposure: 0.1 s at 50 Hz gives every
  // point ~5 observations from slightly different poses, which averages the camera's temporal noise.
  double window_s = config::key(&window_s, "window_s", 0.1, {config::positive, 1.0},
                                "A thermal frame paints the LiDAR points measured within +-window_s/2 of its "
                                "exposure, seconds (0.1 at 50 Hz: ~5 observations per point)");
  // Occlusion z-buffer: the projected points are sparse (an Avia scan puts ~1 point per 14 pixels), so depth
  // is kept per cell of this many pixels, and the nearest depth over (2n+1)^2 cells decides; conservative at
  // silhouettes (a point just beside a nearer object is left unpainted rather than painted with it).
  int zbuffer_cell_px = config::key(&zbuffer_cell_px, "zbuffer_cell_px", 8, {1, 64},
                                    "Occlusion z-buffer cell, pixels: the projected points are sparse, so "
                                    "the nearest depth is kept per cell");
  int zbuffer_dilate_cells = config::key(&zbuffer_dilate_cells, "zbuffer_dilate_cells", 1, {0, 8},
                                         "The nearest depth over (2n+1)^2 cells decides visibility: "
                                         "conservative at silhouettes (0: own cell only)");
  // A point is visible when its depth <= nearest depth + occlusion_tolerance_m + relative * depth (range
  // noise of 2 cm and the slope of a surface seen at an angle inside one cell).
  double occlusion_tolerance_m =
      config::key(&occlusion_tolerance_m, "occlusion_tolerance_m", 0.10, {0.0, 5.0},
                  "A point is visible when its depth <= the nearest depth + this (m) + "
                  "occlusion_tolerance_relative x depth");
  double occlusion_tolerance_relative = config::key(
      &occlusion_tolerance_relative, "occlusion_tolerance_relative", 0.02, {0.0, 1.0},
      "Depth-proportional part of the occlusion tolerance (0 .. 1): surfaces seen at an angle within a cell");
  // Mixed pixels: where the image steps by more than edge_guard_step_k within edge_guard_px of the point
  // (a silhouette against the sky, which gives no LiDAR points for the z-buffer, or against a far
  // background), the point may sample the other side through a small misregistration or the bilinear
  // footprint: it is not painted from this frame. Defects and cracks step by a few kelvin at most and pass;
  // the sky behind an edge is 10-20 K colder. 0 px: off.
  int edge_guard_px =
      config::key(&edge_guard_px, "edge_guard_px", 2, {0, 8},
                  "Mixed pixels: a point whose image neighbourhood of this radius (px) steps by more than "
                  "edge_guard_step_k is not painted from that frame (sky behind an edge); 0: off");
  double edge_guard_step_k =
      config::key(&edge_guard_step_k, "edge_guard_step_k", 5.0, config::positive,
                  "Largest step of the image within edge_guard_px of a painted point, kelvin (defects and "
                  "cracks step by a few K, the sky behind an edge by 10-20 K)");
  // Surfaces whose material is not known: a typical building material (concrete 0.94, brick 0.93).
  double emissivity =
      config::key(&emissivity, "emissivity", 0.95, {config::positive, 1.0},
                  "Emissivity of surfaces whose material is unknown, (0, 1] (concrete 0.94, brick 0.93)");
  // Apparent temperature of what the surfaces reflect (the surroundings).
  double reflected_temperature_c =
      config::key(&reflected_temperature_c, "reflected_temperature_c", 20.0, {-100.0, 300.0},
                  "Apparent temperature of the surroundings the surfaces reflect, degC");
  // Upward-facing surfaces (normal within 60 deg of vertical: roads, decks, roofs) mirror the sky, which is
  // far colder than the surroundings on a clear day (10-20 K); with this on they are corrected with
  // sky_temperature_c instead (a sky-pointed reading or a sky model). Points without a normal keep
  // reflected_temperature_c.
  bool reflect_sky_on_upward_surfaces =
      config::key(&reflect_sky_on_upward_surfaces, "reflect_sky_on_upward_surfaces", false,
                  "Surfaces facing up (normal within 60 deg of vertical: roads, decks) reflect the sky: "
                  "corrected with sky_temperature_c instead of reflected_temperature_c");
  double sky_temperature_c = config::key(&sky_temperature_c, "sky_temperature_c", 0.0, {-100.0, 300.0},
                                         "Apparent temperature of the sky (a clear sky is 10-20 K below the "
                                         "air), degC; used with reflect_sky_on_upward_surfaces");
  double min_range_m =
      config::key(&min_range_m, "min_range_m", 0.5, {0.0, 1e4},
                  "Points closer to the camera than this (m) receive no temperature (the rig, the operator)");
  double max_range_m = config::key(
      &max_range_m, "max_range_m", 60.0, {config::positive, 1e5},
      "Points farther from the camera than this (m) receive no temperature; above fusion.min_range_m");
  // Views at more than this from the surface normal are rejected (emissivity falls off, footprint smears).
  double max_incidence_deg =
      config::key(&max_incidence_deg, "max_incidence_deg", 75.0, {config::positive, 90.0},
                  "Views at more than this angle from the surface normal are rejected, degrees");
  // Pixels this close to the image border are rejected (vignetting, distortion); the weight ramps from 0 to
  // 1 over the next 4 x border_margin_px.
  double border_margin_px = config::key(&border_margin_px, "border_margin_px", 4.0, {0.0, 99.0},
                                        "Pixels this close to the image border are rejected; the weight "
                                        "ramps up over the next 4x this, pixels");
  // Motion blur: weight 1 / (1 + (|omega| / blur_rate_scale_rad_s)^2).
  double blur_rate_scale_rad_s =
      config::key(&blur_rate_scale_rad_s, "blur_rate_scale_rad_s", 1.0, config::positive,
                  "Motion blur weight 1 / (1 + (|omega| / this)^2): the angular rate (rad/s) that halves an "
                  "observation's weight");
  // Support of the per-point normal estimate (plane fit per coarse voxel).
  double normal_voxel_m = config::key(&normal_voxel_m, "normal_voxel_m", 0.25, {0.02, 5.0},
                                      "Support of the per-point surface normal (a plane fit per voxel of "
                                      "this size, m) for the incidence angle");

  // --- thermal voxel map ----------------------------------------------------------------------------
  double voxel_size_m =
      config::key(&voxel_size_m, "voxel_size_m", 0.02, {0.001, 1.0}, "Voxel edge of the thermal map, metres");
  // While the rig is stationary (fixed-view dense mode, paper §4.6) observations go to finer voxels.
  double stationary_voxel_size_m =
      config::key(&stationary_voxel_size_m, "stationary_voxel_size_m", 0.005, {0.001, 1.0},
                  "Finer voxel edge (m) while the LIO reports the rig stationary (fixed-view dense mode); at "
                  "most fusion.voxel_size_m");
  // Tiles the map is cut into for transmission (thermolio/map_tile) and bookkeeping.
  double tile_size_m =
      config::key(&tile_size_m, "tile_size_m", 4.0, {0.5, 100.0},
                  "Edge of the cubic tiles the map is cut into for thermolio/map_tile, metres");
  // Bounded memory: beyond this many voxels new voxels are refused (counted, reported in Health); existing
  // voxels keep being updated. 30 M voxels is ~2 GB.
  std::size_t max_voxels = config::key(&max_voxels, "max_voxels", 30'000'000, {1000, 2'000'000'000},
                                       "Bounded memory: beyond this many voxels new voxels are refused "
                                       "(counted, logged); existing ones keep being updated (30 M is ~2 GB)");

  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key> ("fusion.window_s: value -1.0 is out of range; ...").
  void validate(const std::string& where = "fusion") const;
};

}  // namespace thermolio::fusion
