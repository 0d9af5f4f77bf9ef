#pragma once
// The tunables of thermal anomaly detection on the model's surfaces (SurfacePatches, SurfaceBackground,
// AnomalyDetector), one struct, each key declared once beside its field (the daemon's `anomaly:` section and
// `thermolio-analyze anomalies --set KEY=VALUE` read the same keys). Units in the names.
#include "common/config/Key.hpp"

namespace thermolio::anomaly {

struct AnomalyConfig {
  // --- surfaces: a plane per cell -----------------------------------------------------------------
  double cell_size_m = config::key(&cell_size_m, "cell_size_m", 0.25, {0.05, 5.0},
                                   "Surface cells: up to two planes are fitted in each cube of this edge, m");
  double plane_tolerance_m = config::key(&plane_tolerance_m, "plane_tolerance_m", 0.03, {0.001, 1.0},
                                         "A voxel lies on a cell's plane within this distance, m");
  int min_plane_voxels = config::key(&min_plane_voxels, "min_plane_voxels", 12, {3, 100000},
                                     "Fewest voxels of a cell's plane (fewer: clutter, not examined)");
  // Voxels this close to another plane of the cell or of a neighbouring cell are edges: the camera blurs the
  // two surfaces' temperatures together there, so they are neither background nor anomaly.
  double edge_margin_m = config::key(&edge_margin_m, "edge_margin_m", 0.06, {0.0, 1.0},
                                     "Voxels this close to another surface (a corner, a step) are edges and "
                                     "are not examined, m");
  // --- background --------------------------------------------------------------------------------
  double background_radius_m =
      config::key(&background_radius_m, "background_radius_m", 2.0, {0.1, 20.0},
                  "Background of a voxel: its surface's cells within this radius, m (wider than the largest "
                  "anomaly, so that the surface's own temperature stays the most common one)");
  double background_window_c =
      config::key(&background_window_c, "background_window_c", 0.2, {0.01, 10.0},
                  "Background: the most common temperature of the surface, within +-this (or twice the local "
                  "scatter), degC");
  double same_surface_angle_deg =
      config::key(&same_surface_angle_deg, "same_surface_angle_deg", 15.0, {0.1, 90.0},
                  "Cells whose planes differ by less than this belong to one surface, deg");
  double same_surface_offset_m = config::key(&same_surface_offset_m, "same_surface_offset_m", 0.05, {0.001, 1.0},
                                             "... and whose centres lie this close to each other's plane, m");
  // A reading at grazing incidence is biased (emissivity falls off, the sky's reflection rises): a surface
  // seen only that way, e.g. the far ground, looks colder than it is, so such voxels are not examined.
  double min_observation_weight =
      config::key(&min_observation_weight, "min_observation_weight", 0.1, {0.0, 1.0},
                  "Voxels whose observations' mean quality weight (the fusion's incidence, range, border and "
                  "blur factors) is below this are not examined");
  // --- detection ---------------------------------------------------------------------------------
  // The camera's NETD bounds a voxel's noise from below however many observations it averages.
  double camera_netd_c =
      config::key(&camera_netd_c, "camera_netd_c", 0.05, {0.0, 5.0}, "The camera's NETD, degC");
  double detection_sigma = config::key(&detection_sigma, "detection_sigma", 4.0, {1.0, 50.0},
                                       "A voxel is anomalous beyond this many standard deviations of its "
                                       "surface's local scatter (and its own noise)");
  double min_detection_delta_c =
      config::key(&min_detection_delta_c, "min_detection_delta_c", 0.25, {0.0, 50.0},
                  "... and at least this far from its background, degC");
  // A cluster's extent is where its contrast is at least this fraction of its peak: the half-maximum contour,
  // independent of how strong the anomaly is.
  double extent_fraction = config::key(&extent_fraction, "extent_fraction", 0.5, {0.05, 0.95},
                                       "A cluster extends to where |dT| falls below this fraction of its peak");
  double min_report_delta_c =
      config::key(&min_report_delta_c, "min_report_delta_c", 0.4, {0.0, 50.0},
                  "Clusters whose peak |dT| is below this are not reported, degC");
  double min_report_area_m2 = config::key(&min_report_area_m2, "min_report_area_m2", 0.05, {0.0, 1000.0},
                                          "Clusters smaller than this are not reported (cracks: see "
                                          "min_crack_length_m), m^2");
  // Moisture, cracks and hollow layers change a surface's temperature by a few degrees; a shadow's edge on a
  // sunlit road or a heat source (a lamp, an exhaust) by tens.
  double max_defect_delta_c =
      config::key(&max_defect_delta_c, "max_defect_delta_c", 8.0, {0.1, 200.0},
                  "Clusters whose mean |dT| exceeds this are set aside (a sun/shade boundary, a heat source), degC");
  // --- kinds -------------------------------------------------------------------------------------
  double crack_max_width_m = config::key(&crack_max_width_m, "crack_max_width_m", 0.12, {0.001, 1.0},
                                         "A cluster at most this wide ...");
  double crack_min_aspect = config::key(&crack_min_aspect, "crack_min_aspect", 4.0, {1.0, 1000.0},
                                        "... and this many times longer than wide is a crack");
  double min_crack_length_m = config::key(&min_crack_length_m, "min_crack_length_m", 0.3, {0.0, 100.0},
                                          "Cracks shorter than this are not reported, m");
  double bridge_min_aspect = config::key(&bridge_min_aspect, "bridge_min_aspect", 3.0, {1.0, 1000.0},
                                         "A warm cluster this elongated (wider than a crack) is a thermal bridge; "
                                         "a compact warm one a delamination");
  // Material defects have soft edges (heat spreads); glass and polished metal mirror their surroundings and
  // shadows fall on sunlit surfaces with sharp ones. A cluster (not a crack) whose contrast rises from 25 % to
  // 75 % of its peak within reflection_max_edge_width_m is set aside; a large one is also a reflection that
  // leaves every background.
  double reflection_max_edge_width_m =
      config::key(&reflection_max_edge_width_m, "reflection_max_edge_width_m", 0.04, {0.0, 10.0},
                  "Clusters (not cracks) whose contrast rises from 25 % to 75 % of its peak within this distance "
                  "are set aside: reflections (glass) and shadows, m");
  double reflection_min_area_m2 =
      config::key(&reflection_min_area_m2, "reflection_min_area_m2", 0.5, {0.0, 1000.0},
                  "Sharp-edged clusters at least this large are reflections and leave every background, m^2");
  double reflection_margin_m =
      config::key(&reflection_margin_m, "reflection_margin_m", 0.15, {0.0, 2.0},
                  "Clusters mostly within this distance of a reflection (a window's frame, its blurred edge) are "
                  "not reported, m (0: off)");
};

}  // namespace thermolio::anomaly
