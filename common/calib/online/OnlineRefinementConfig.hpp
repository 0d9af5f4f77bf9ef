#pragma once
// Tunables of the online refinement of T_cam_lidar (issue 14 §5, common/calib/online/OnlineExtrinsicRefiner):
// which thermal frames become views, how much of the LIO's cloud each view's LiDAR edges are taken from, how
// many views one solve uses, and when a solved T_cam_lidar differs enough from the one in force to be
// proposed. The stages' own keys (lidar_edges.*, thermal_edges.*, solver.*) are the offline solver's, so a
// rig that calibrates offline with a given set of keys refines online with the same.
#include <cstddef>
#include <string>
#include <vector>

#include "common/calib/extrinsic/ExtrinsicSolver.hpp"
#include "common/calib/extrinsic/ThermalEdges.hpp"
#include "common/calib/lidar_edges/LidarEdgeConfig.hpp"
#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct OnlineRefinementConfig {
  // A view: one thermal frame and the LIO's world points of +-cloud_window_s/2 about its exposure, moved into
  // the LiDAR frame at the exposure by the LIO's poses. The non-repetitive pattern needs about a second to
  // cover the planes the edges come from (a static capture accumulates 15 s).
  double keyframe_interval_s =
      config::key(&keyframe_interval_s, "keyframe_interval_s", 2.0, {0.1, 600.0},
                  "A thermal frame becomes a view at most this often, seconds of data");
  double cloud_window_s = config::key(&cloud_window_s, "cloud_window_s", 2.0, {0.1, 10.0},
                                      "Each view's LiDAR edges come from the LIO's points within +-half this "
                                      "of the frame's exposure, seconds");
  // A view closer than this to the previous one (and turned less) adds little that is new: skipped.
  double min_keyframe_motion_m =
      config::key(&min_keyframe_motion_m, "min_keyframe_motion_m", 0.3, config::non_negative,
                  "A frame becomes a view only when the rig moved at least this far since the last view "
                  "(or turned min_keyframe_rotation_deg), metres");
  double min_keyframe_rotation_deg =
      config::key(&min_keyframe_rotation_deg, "min_keyframe_rotation_deg", 10.0, config::non_negative,
                  "... or turned at least this far, degrees");
  std::size_t window_views = config::key(&window_views, "window_views", std::size_t{12}, {2, 200},
                                         "A solve uses the newest this many views (older ones are dropped)");
  std::size_t min_views = config::key(&min_views, "min_views", std::size_t{4}, {1, 200},
                                      "No solve before this many views with LiDAR and thermal edges");
  // The edge points of one view at most (evenly thinned): a near wall would otherwise outweigh the rest.
  std::size_t max_edge_points_per_view =
      config::key(&max_edge_points_per_view, "max_edge_points_per_view", std::size_t{1500}, {10, 1000000},
                  "Each view contributes at most this many LiDAR edge points (evenly thinned)");

  // The decision. A solve's correction (against the T_cam_lidar in force) is significant when, about some
  // axis of the camera frame, it is more than significance_sigma of the solve's own standard deviations and
  // the whole correction is at least min_change_deg or min_change_m. It is proposed once `confirmations`
  // consecutive solves, each with a new view, are significant and agree with the newest within
  // agreement_sigma of their deviations (or the min_change_*, whichever is larger). A rig already right
  // gives corrections within its noise: nothing is proposed, nothing drifts.
  double significance_sigma =
      config::key(&significance_sigma, "significance_sigma", 3.0, config::positive,
                  "A correction is significant beyond this many of the solve's standard deviations");
  double min_change_deg = config::key(&min_change_deg, "min_change_deg", 0.1, config::non_negative,
                                      "Corrections that rotate less than this (and move less than "
                                      "min_change_m) are never proposed, degrees");
  double min_change_m = config::key(&min_change_m, "min_change_m", 0.005, config::non_negative,
                                    "Corrections that move less than this (and rotate less than "
                                    "min_change_deg) are never proposed, metres");
  int confirmations = config::key(&confirmations, "confirmations", 2, {1, 100},
                                  "Consecutive significant solves that must agree before a proposal");
  double agreement_sigma = config::key(&agreement_sigma, "agreement_sigma", 3.0, config::positive,
                                       "Confirming solves agree within this many standard deviations");

  // Each view's Fig. 4 panels (thermal edges; LiDAR depth and edges through the rig in force) as PNGs, for
  // an engineer to see what the refinement works on.
  std::string figures_directory =
      config::key(&figures_directory, "figures_directory", "",
                  "Write each view's figures (thermal edges, LiDAR depth and edges through the rig in force) "
                  "into this folder as view-N_*.png; empty: none");

  // The solve (solver.* below, the offline solver's keys) with online overrides: a coarse search over a
  // narrow grid (a running rig is near its calibration; the offline grid spans +-10 deg for CAD guesses), and
  // these. On the move, many plane intersections have no
  // thermal edge (two faces of one material at one temperature), so fewer points match than in a calibration
  // scene; and the scenes of a walk are far (5-30 m) next to a 10 cm baseline, so the edges hardly observe
  // the translation while wrong matches pull on it: the translation is held to the rig in force (a CAD
  // translation is good to a few mm; 1 cm of it moves a point 10 m away by 0.4 px) unless this is widened.
  // A 1 deg error moves an edge ~7 px (f ~400 px). The offline radii (30, 20, 10, 5 px) and the offline
  // coarse grid both let the many LiDAR edges without a thermal twin reach parallel neighbours (a deck's two
  // edges, a railing, a shadow) on the walk's views, and the solve settled 4-8 deg off; radii of 12, 8, 5 px
  // keep to the basin of a rig up to ~1.5 deg off (the simulator's overpass walk, two perturbations). The
  // coarse grid stays available for a rig known to be further off.
  double coarse_search_range_deg =
      config::key(&coarse_search_range_deg, "coarse_search_range_deg", 0.0, {0.0, 10.0},
                  "The coarse rotation search spans +-this about the rig in force in steps of a tenth of it, "
                  "degrees (overrides solver.coarse_*; 0: none)");
  std::vector<double> match_radius_px =
      config::key(&match_radius_px, "match_radius_px", {12, 8, 5}, config::Check<double>(config::positive),
                  "Match radius of each stage of the online solve, pixels, never growing (overrides "
                  "solver.match_radius_px)");
  double min_match_fraction =
      config::key(&min_match_fraction, "min_match_fraction", 0.3, {0.0, 1.0},
                  "Least fraction of the views' edge points inside the image that must match at the last "
                  "radius (overrides solver.min_match_fraction online)");
  double prior_translation_sigma_m =
      config::key(&prior_translation_sigma_m, "prior_translation_sigma_m", 0.0005, config::positive,
                  "The translation in force as a prior, 1 sigma per axis, metres (overrides "
                  "solver.prior_translation_sigma_m online; small: the translation is held)");
  // Online refinement corrects a rig that moved a little (a knock, a remount, heat); a solve that wants more
  // found wrong edges, or the rig needs an offline calibration (thermolio-calib extrinsic).
  double max_correction_deg = config::key(
      &max_correction_deg, "max_correction_deg", 2.0, config::positive,
      "A solve rotating the rig in force by more than this is refused (recalibrate offline), degrees");
  double max_correction_m = config::key(
      &max_correction_m, "max_correction_m", 0.05, config::positive,
      "A solve moving the rig in force by more than this is refused (recalibrate offline), metres");
  double max_rms_residual_px =
      config::key(&max_rms_residual_px, "max_rms_residual_px", 1.0, config::positive,
                  "A solve whose RMS point-to-line residual exceeds this is refused (poor fit), pixels");

  LidarEdgeConfig lidar_edges = config::group(&lidar_edges, "lidar_edges");
  ThermalEdgeConfig thermal_edges = config::group(&thermal_edges, "thermal_edges");
  ExtrinsicSolverConfig solver = config::group(&solver, "solver");

  // The keys' own checks and min_views <= window_views; throws config::KeyRefused naming `where`.<key>.
  void validate(const std::string& where = "calibration.online") const;
};

}  // namespace thermolio::calib
