#pragma once
// Settings of the thermal-LiDAR fusion (paper §3.1, §3.4): how a thermal frame paints LiDAR points, which
// observations count and how much, and the thermal voxel map they build. One struct for the whole stage so
// the daemon can expose every field as a `fusion.*` key; units in the names.
#include <cstddef>

namespace thermolio::fusion {

struct FusionConfig {
  // --- painting -------------------------------------------------------------------------------------
  // A frame paints the points measured within +-window_s/2 of its exposure: 0.1 s at 50 Hz gives every
  // point ~5 observations from slightly different poses, which averages the camera's temporal noise.
  double window_s = 0.1;
  // Occlusion z-buffer: the projected points are sparse (an Avia scan puts ~1 point per 14 pixels), so depth
  // is kept per cell of this many pixels, and the nearest depth over (2n+1)^2 cells decides; conservative at
  // silhouettes (a point just beside a nearer object is left unpainted rather than painted with it).
  int zbuffer_cell_px = 8;
  int zbuffer_dilate_cells = 1;
  // A point is visible when its depth <= nearest depth + occlusion_tolerance_m + relative * depth (range
  // noise of 2 cm and the slope of a surface seen at an angle inside one cell).
  double occlusion_tolerance_m = 0.10;
  double occlusion_tolerance_relative = 0.02;
  // Mixed pixels: where the image steps by more than edge_guard_step_k within edge_guard_px of the point
  // (a silhouette against the sky, which gives no LiDAR points for the z-buffer, or against a far
  // background), the point may sample the other side through a small misregistration or the bilinear
  // footprint: it is not painted from this frame. Defects and cracks step by a few kelvin at most and pass;
  // the sky behind an edge is 10-20 K colder. 0 px: off.
  int edge_guard_px = 2;
  double edge_guard_step_k = 5.0;
  // Surfaces whose material is not known: a typical building material (concrete 0.94, brick 0.93).
  double emissivity = 0.95;
  // Apparent temperature of what the surfaces reflect (the surroundings).
  double reflected_temperature_c = 20.0;
  // Upward-facing surfaces (normal within 60 deg of vertical: roads, decks, roofs) mirror the sky, which is
  // far colder than the surroundings on a clear day (10-20 K); with this on they are corrected with
  // sky_temperature_c instead (a sky-pointed reading or a sky model). Points without a normal keep
  // reflected_temperature_c.
  bool reflect_sky_on_upward_surfaces = false;
  double sky_temperature_c = 0.0;
  double min_range_m = 0.5;
  double max_range_m = 60.0;
  // Views at more than this from the surface normal are rejected (emissivity falls off, footprint smears).
  double max_incidence_deg = 75.0;
  // Pixels this close to the image border are rejected (vignetting, distortion); the weight ramps from 0 to
  // 1 over the next 4 x border_margin_px.
  double border_margin_px = 4.0;
  // Motion blur: weight 1 / (1 + (|omega| / blur_rate_scale_rad_s)^2).
  double blur_rate_scale_rad_s = 1.0;
  // Support of the per-point normal estimate (plane fit per coarse voxel).
  double normal_voxel_m = 0.25;

  // --- thermal voxel map ----------------------------------------------------------------------------
  double voxel_size_m = 0.02;
  // While the rig is stationary (fixed-view dense mode, paper §4.6) observations go to finer voxels.
  double stationary_voxel_size_m = 0.005;
  // Tiles the map is cut into for transmission (thermolio/map_tile) and bookkeeping.
  double tile_size_m = 4.0;
  // Bounded memory: beyond this many voxels new voxels are refused (counted, reported in Health); existing
  // voxels keep being updated. 30 M voxels is ~2 GB.
  std::size_t max_voxels = 30'000'000;

  // Throws std::invalid_argument naming the field ("FusionConfig.window_s must be > 0, got -1").
  void validate() const;
};

}  // namespace thermolio::fusion
