#pragma once
// The tunables of SurfaceSegmenter, declared once with their defaults, units and ranges (config::key: the
// command's --set KEY=VALUE and its help read them). The defaults suit a 2 cm thermal voxel map of a
// building or a bridge scanned from the ground.
#include <numbers>

#include "common/config/Key.hpp"

namespace thermolio::analyze::segment {

// The config says degrees; the code works in radians.
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;

struct SegmenterConfig {
  // Working cells: voxels are grouped into cubes of this edge; normals, regions and rules work on cells,
  // temperatures (windows, statistics) on the voxels themselves.
  double cell_size_m = config::key(&cell_size_m, "cell_size_m", 0.05, {0.01, 1.0},
                                   "Edge of the working cells (normals, regions), m");
  int normal_radius_cells = config::key(&normal_radius_cells, "normal_radius_cells", 2, {1, 4},
                                        "A cell's normal is fitted to the voxels this many cells around it");

  // Ground: the lowest well-supported level of near-horizontal cells, then a plane fitted there (RANSAC).
  double ground_max_tilt_deg = config::key(&ground_max_tilt_deg, "ground_max_tilt_deg", 10.0, {0.5, 45.0},
                                           "Largest tilt of a ground cell's normal from vertical, deg");
  double ground_distance_m = config::key(&ground_distance_m, "ground_distance_m", 0.04, {0.005, 0.5},
                                         "Largest distance of a ground cell from the ground plane, m");
  double ground_level_share =
      config::key(&ground_level_share, "ground_level_share", 0.2, {0.01, 1.0},
                  "A height bin is the ground level when it holds this share of the fullest bin's cells");

  // Region growing (PCL) over the cells that are not ground.
  int region_neighbours = config::key(&region_neighbours, "region_neighbours", 16, {4, 100},
                                      "Neighbours each cell is compared with");
  double region_smoothness_deg = config::key(&region_smoothness_deg, "region_smoothness_deg", 8.0,
                                             {0.5, 45.0}, "Largest normal change between neighbours, deg");
  double region_curvature = config::key(&region_curvature, "region_curvature", 0.08, {0.0, 1.0},
                                        "Cells flatter than this (lambda_min / sum) grow a region further");
  int region_min_cells =
      config::key(&region_min_cells, "region_min_cells", 10, {1, 100000}, "Smallest region, cells");

  // Regions that are not vertical are split into planes (RANSAC): a ramp and its landing, a tread and the
  // ramp beside it.
  double plane_distance_m = config::key(&plane_distance_m, "plane_distance_m", 0.015, {0.001, 0.5},
                                        "Largest distance of a cell from its plane when splitting, m");
  double plane_min_area_m2 = config::key(&plane_min_area_m2, "plane_min_area_m2", 0.5, {0.0, 1e4},
                                         "Smallest plane split off a region, m^2");

  // Orientation of a region's plane: tilt of its normal from vertical.
  double horizontal_max_tilt_deg = config::key(&horizontal_max_tilt_deg, "horizontal_max_tilt_deg", 2.5,
                                               {0.1, 30.0}, "A region tilted less is horizontal, deg");
  double vertical_min_tilt_deg = config::key(&vertical_min_tilt_deg, "vertical_min_tilt_deg", 70.0,
                                             {30.0, 89.9}, "A region tilted more is vertical, deg");

  // Slopes: a ramp climbs from the ground gently; a slab stair (or the envelope of one) steeply.
  double ramp_max_slope_deg = config::key(&ramp_max_slope_deg, "ramp_max_slope_deg", 12.0, {1.0, 30.0},
                                          "Steepest ramp, deg (1:12 is 4.8)");
  double ramp_min_area_m2 =
      config::key(&ramp_min_area_m2, "ramp_min_area_m2", 1.0, {0.0, 1e4}, "Smallest ramp, m^2");
  double ramp_max_foot_height_m = config::key(&ramp_max_foot_height_m, "ramp_max_foot_height_m", 0.3,
                                              {0.0, 10.0}, "A ramp's lowest point is this near the ground, m");
  double stair_min_slope_deg = config::key(&stair_min_slope_deg, "stair_min_slope_deg", 20.0, {5.0, 80.0},
                                           "Gentlest slab stair, deg");
  double stair_max_slope_deg = config::key(&stair_max_slope_deg, "stair_max_slope_deg", 50.0, {5.0, 89.0},
                                           "Steepest slab stair, deg");
  double stair_min_area_m2 =
      config::key(&stair_min_area_m2, "stair_min_area_m2", 1.0, {0.0, 1e4}, "Smallest slab stair, m^2");

  // Steps: treads (small horizontal regions above the ground) one rise apart, touching in plan.
  double step_min_rise_m =
      config::key(&step_min_rise_m, "step_min_rise_m", 0.08, {0.01, 1.0}, "Lowest step rise, m");
  double step_max_rise_m =
      config::key(&step_max_rise_m, "step_max_rise_m", 0.25, {0.01, 1.0}, "Highest step rise, m");
  double tread_max_tilt_deg = config::key(&tread_max_tilt_deg, "tread_max_tilt_deg", 10.0, {0.1, 30.0},
                                          "Largest tilt of a tread (a narrow strip's fit tilts), deg");
  double tread_max_depth_m =
      config::key(&tread_max_depth_m, "tread_max_depth_m", 0.6, {0.1, 5.0}, "Deepest tread, m");
  double tread_min_area_m2 =
      config::key(&tread_min_area_m2, "tread_min_area_m2", 0.1, {0.0, 100.0}, "Smallest tread, m^2");
  double tread_max_gap_m = config::key(&tread_max_gap_m, "tread_max_gap_m", 0.15, {0.0, 2.0},
                                       "Largest plan gap between consecutive treads, m");
  int stair_min_treads =
      config::key(&stair_min_treads, "stair_min_treads", 2, {2, 100}, "Fewest treads of a flight");
  double landing_max_area_m2 = config::key(&landing_max_area_m2, "landing_max_area_m2", 12.0, {0.0, 1e4},
                                           "Largest landing joined to a flight, m^2");

  // Slabs overhead: a canopy when small, a deck when large.
  double overhead_min_height_m = config::key(&overhead_min_height_m, "overhead_min_height_m", 2.2,
                                             {0.5, 100.0}, "Lowest overhead slab above the ground, m");
  double deck_min_area_m2 =
      config::key(&deck_min_area_m2, "deck_min_area_m2", 15.0, {0.0, 1e5}, "Smallest deck, m^2");

  // The small faces of a structure (risers, a ramp's side, a canopy's edge) are the regions lying for the
  // most part inside its box grown by this margin.
  double part_margin_m = config::key(&part_margin_m, "part_margin_m", 0.1, {0.0, 2.0},
                                     "Margin round a structure's box for its small faces, m");
  double part_min_share = config::key(&part_min_share, "part_min_share", 0.8, {0.0, 1.0},
                                      "Share of a region's cells inside that box to join it");
  double part_max_area_m2 = config::key(&part_max_area_m2, "part_max_area_m2", 3.0, {0.0, 1e4},
                                        "Largest region that joins a structure as a small face, m^2");

  // Walls: tall vertical regions, and the small vertical regions standing on them (jambs, reveals).
  double wall_min_height_m =
      config::key(&wall_min_height_m, "wall_min_height_m", 1.8, {0.1, 100.0}, "Lowest wall, m");
  double wall_min_width_m =
      config::key(&wall_min_width_m, "wall_min_width_m", 3.0, {0.1, 1000.0}, "Narrowest wall, m");
  double wall_attach_distance_m = config::key(&wall_attach_distance_m, "wall_attach_distance_m", 0.2,
                                              {0.0, 2.0}, "Parts this near a wall's plane are wall, m");

  // Columns: compact tall objects whose top meets an overhead slab.
  double column_max_width_m =
      config::key(&column_max_width_m, "column_max_width_m", 3.0, {0.05, 20.0}, "Widest column, m");
  double column_min_height_m =
      config::key(&column_min_height_m, "column_min_height_m", 1.5, {0.1, 100.0}, "Lowest column, m");
  double column_top_gap_m = config::key(&column_top_gap_m, "column_top_gap_m", 0.4, {0.0, 5.0},
                                        "Largest gap between a column's top and its slab, m");

  // Windows: colder, uniform rectangles in a wall's plane (glass mirrors the sky and is colder than brick
  // at night and under a clear sky).
  double window_min_contrast_c = config::key(&window_min_contrast_c, "window_min_contrast_c", 2.2,
                                             {0.1, 50.0}, "A window's core is this much colder than its wall, degC");
  double window_min_area_m2 =
      config::key(&window_min_area_m2, "window_min_area_m2", 0.3, {0.0, 1e3}, "Smallest window, m^2");
  double window_min_fill = config::key(&window_min_fill, "window_min_fill", 0.6, {0.0, 1.0},
                                       "Share of its rectangle a window's core fills");
  double window_plane_distance_m = config::key(&window_plane_distance_m, "window_plane_distance_m", 0.05,
                                               {0.0, 1.0}, "Largest distance of glass from its wall's plane, m");
};

}  // namespace thermolio::analyze::segment
