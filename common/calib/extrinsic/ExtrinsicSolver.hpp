#pragma once
// Targetless LiDAR-thermal extrinsic calibration (paper §3.3): the maximum-likelihood solve of T_cam_lidar
// from LiDAR edge points and thermal edges.
//   - start: the initial guess (the rig's CAD), improved by a coarse rotation search (CoarseSearch);
//   - data association: EdgeMatching (Eq. 5, parallel-direction check), re-done every iteration, with a
//     match radius that shrinks stage by stage (match_radius_px: coarse radii pull a poor initial guess
//     in, fine ones keep only close, correct matches);
//   - noise model: LidarPointNoise (Eq. 6-9) through the projection onto the line normal plus the pixel
//     noise sigma_I (PointToLineResidual), so each residual gets its own variance;
//   - optimisation: Levenberg-Marquardt on the left perturbation of SE(3) (Eq. 11-12); the step is the MLE
//     step of Eq. 13, with a robust gate and a Huber weight against the wrong matches a coarse radius lets
//     in, and the initial guess as a weak prior (directions the edges do not observe stay put);
//   - result: T_cam_lidar, its covariance (the inverse information matrix of the last stage), residual
//     statistics and a verdict.
// use_noise_model = false is the unweighted point-to-line baseline: every residual weighs the same (the
// same pipeline otherwise), and the covariance is scaled by the residuals' sample variance.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "common/calib/extrinsic/EdgeMatching.hpp"
#include "common/calib/extrinsic/ExtrinsicView.hpp"
#include "common/calib/extrinsic/LidarPointNoise.hpp"
#include "common/calib/extrinsic/ThermalEdges.hpp"
#include "common/calib/lidar_edges/LidarEdge.hpp"
#include "common/camera/CameraIntrinsics.hpp"
#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct ExtrinsicSolverConfig {
  bool use_noise_model = config::key(
      &use_noise_model, "use_noise_model", true,
      "Weigh each residual by its own variance (the LiDAR/pixel noise model); false: the unweighted "
      "point-to-line baseline");
  double pixel_sigma_px = config::key(&pixel_sigma_px, "pixel_sigma_px", 1.5, config::positive,
                                      "Pixel noise of a thermal edge, 1 sigma (sigma_I of Eq. 10), pixels");
  LidarNoiseConfig noise = config::group(&noise, "noise");  // LiDAR bearing and range noise (Eq. 6-7)
  std::vector<double> match_radius_px = config::key(
      &match_radius_px, "match_radius_px", {30, 20, 10, 5}, config::Check<double>(config::positive),
      "Match radius of each stage, pixels: one stage per radius, never growing (wide radii pull a "
      "poor start in, narrow ones keep the close, right matches)");
  // Data association (Eq. 5, the parallel-direction check), re-done every iteration at the stage's radius.
  EdgeMatchingConfig matching = config::group(&matching, "matching");
  int max_iterations = config::key(&max_iterations, "max_iterations", 30, {1, 1000},
                                   "Levenberg-Marquardt iterations per stage at most");
  // A stage ends when the step is below both (rotation rad, translation m).
  double step_tolerance_rad =
      config::key(&step_tolerance_rad, "step_tolerance_rad", 1e-7, config::positive,
                  "A stage ends when its step rotates less than this, radians (and moves less than "
                  "step_tolerance_m)");
  double step_tolerance_m =
      config::key(&step_tolerance_m, "step_tolerance_m", 1e-6, config::positive,
                  "A stage ends when its step moves less than this, metres (and rotates "
                  "less than step_tolerance_rad)");
  // Huber threshold in sigmas of each residual (0: plain least squares).
  double huber_threshold_sigma =
      config::key(&huber_threshold_sigma, "huber_threshold_sigma", 2.0, config::non_negative,
                  "Huber threshold in standard deviations of each residual (0: plain least squares)");
  // Outlier gate: matches with |r| / sigma_r above outlier_gate_mad x 1.4826 x the median of |r| / sigma_r
  // (and above outlier_floor_sigma) are dropped each iteration (0: keep all). A gate of 3 also dropped
  // right matches while the first, wide stage was still far off (2 of 20 synthetic starts lost).
  double outlier_gate_mad =
      config::key(&outlier_gate_mad, "outlier_gate_mad", 5.0, config::non_negative,
                  "Matches whose normalised residual exceeds this many robust standard deviations (1.4826 x "
                  "MAD) are dropped each iteration (0: keep all)");
  double outlier_floor_sigma =
      config::key(&outlier_floor_sigma, "outlier_floor_sigma", 1.0, config::positive,
                  "The outlier gate never drops a match within this many of its own standard deviations");
  // The initial guess (the rig's CAD) as a weak prior on the pose, per axis (0: none). It only matters in
  // directions the edges barely observe; the verdict still refuses a result those leave poorly constrained.
  double prior_rotation_sigma_deg =
      config::key(&prior_rotation_sigma_deg, "prior_rotation_sigma_deg", 5.0, config::non_negative,
                  "The initial guess as a weak prior on the rotation, 1 sigma per axis, degrees (0: none)");
  double prior_translation_sigma_m =
      config::key(&prior_translation_sigma_m, "prior_translation_sigma_m", 0.2, config::non_negative,
                  "The initial guess as a weak prior on the translation, 1 sigma per axis, metres (0: none)");
  // Coarse rotation search around the initial guess before the fine solve (CoarseSearch.hpp): on by
  // default, a CAD guess a few degrees off in a scene of parallel edges converges to a wrong neighbour
  // without it (simulated calibration scene, 3 deg / 10 cm starts: 5 of 20 right without, 18 of 20 with a
  // 1 deg grid, 20 of 20 with 0.5 deg). The grid is refined at a quarter of the step. It spans +-10 deg in
  // 0.7 deg steps (29^3 poses): a start 5 deg off about a random axis can be more than 4 deg off about one
  // camera axis, outside the former +-4 deg grid (3 of 12 such simulated starts settled 4 deg off, and were
  // accepted); with +-10 / 0.7 deg 12 of 12 starts exactly 10 deg off and 20 of 20 random ones up to 3 deg
  // converge, at no measurable cost in run time.
  bool coarse_search = config::key(&coarse_search, "coarse_search", true,
                                   "Search a grid of rotations about the initial guess before the fine solve "
                                   "(a CAD guess a few degrees off among parallel edges needs it)");
  double coarse_rotation_range_deg = config::key(
      &coarse_rotation_range_deg, "coarse_rotation_range_deg", 10.0, config::non_negative,
      "The coarse search's grid spans +-this about each axis, degrees (0: no search; at most 30)");
  double coarse_rotation_step_deg =
      config::key(&coarse_rotation_step_deg, "coarse_rotation_step_deg", 0.7, config::positive,
                  "Step of the coarse search's grid, degrees (refined at a quarter of it); at least "
                  "coarse_rotation_range_deg / 15");

  // Verdicts.
  std::size_t min_matches =
      config::key(&min_matches, "min_matches", std::size_t{30}, config::at_least<std::size_t>(6),
                  "Fewer matches in any stage: refused (six unknowns)");
  // Of the edge points inside the image, at least this fraction must match at the last radius: a solve
  // that settled on wrong neighbouring edges leaves many points without a parallel edge nearby.
  double min_match_fraction =
      config::key(&min_match_fraction, "min_match_fraction", 0.6, {0.0, 1.0},
                  "Least fraction of the edge points inside the image that match at the last radius");
  // Image-line normals must span two directions: the smaller eigenvalue of their 2x2 second moment over
  // the larger at least this (edges in one direction leave a rotation and a translation unobservable).
  double min_direction_spread =
      config::key(&min_direction_spread, "min_direction_spread", 0.05, {0.0, 1.0},
                  "Least ratio of the smaller to the larger eigenvalue of the image lines' normals' second "
                  "moment (edges in one direction only: degenerate)");
  // Standard deviations of the result (from its covariance) above these: degenerate geometry.
  double max_rotation_sigma_deg =
      config::key(&max_rotation_sigma_deg, "max_rotation_sigma_deg", 0.5, config::positive,
                  "A result whose rotation is less certain than this, 1 sigma per axis, degrees: degenerate");
  double max_translation_sigma_m = config::key(
      &max_translation_sigma_m, "max_translation_sigma_m", 0.05, config::positive,
      "A result whose translation is less certain than this, 1 sigma per axis, metres: degenerate");
  // A result further than this from the initial guess: diverged.
  double max_correction_deg =
      config::key(&max_correction_deg, "max_correction_deg", 15.0, config::positive,
                  "A result rotated further than this from the initial guess, degrees: "
                  "diverged");
  double max_correction_m = config::key(&max_correction_m, "max_correction_m", 0.5, config::positive,
                                        "A result moved further than this from the initial guess, metres: "
                                        "diverged");

  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>.
  void validate(const std::string& where = "extrinsic.solver") const;
};

struct ExtrinsicStage {
  double match_radius_px = 0;
  int iterations = 0;
  std::size_t matches = 0;   // inliers at the stage's final estimate
  std::size_t outliers = 0;  // associated but gated out
  double rms_residual_px = 0;
  EdgeMatchStats match_stats;
};

struct ExtrinsicSolution {
  bool converged = false;
  std::string verdict;  // "ok" or why the result is refused
  Eigen::Isometry3d T_cam_lidar = Eigen::Isometry3d::Identity();
  // Of the left perturbation (Eq. 11) of the result: [rotation rad (camera frame), translation m].
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  std::size_t matches = 0;   // inliers in the last stage
  std::size_t outliers = 0;  // gated out in the last stage
  double rms_residual_px = 0;
  double median_residual_px = 0;  // of |r|
  double normalised_rms = 0;      // sqrt(mean(r^2 / sigma_r^2)); ~1 when the noise model fits
  int iterations = 0;             // over all stages
  std::vector<ExtrinsicStage> stages;
  std::vector<EdgeMatch> final_matches;
  double direction_spread = 0;           // see ExtrinsicSolverConfig::min_direction_spread
  double coarse_initial_score_px = 0;    // coarse search, when run
  double coarse_best_score_px = 0;
  Eigen::Isometry3d initial_T_cam_lidar = Eigen::Isometry3d::Identity();
};

// Refusals come back as converged = false with a verdict ("no thermal edges", "no LiDAR edge points",
// "no matches: ...", "poor fit: ...", "degenerate geometry: ...", "diverged: ..."); an invalid config or intrinsics, a
// non-finite initial guess, or thermal edges of an image of another size than the camera's throw
// std::invalid_argument naming the field or input.
ExtrinsicSolution solve_extrinsic(const LidarEdges& lidar_edges, const ThermalEdges& thermal_edges,
                                  const camera::CameraIntrinsics& intrinsics,
                                  const Eigen::Isometry3d& initial_T_cam_lidar,
                                  const ExtrinsicSolverConfig& config = {});

// Several still positions of the rig (ExtrinsicView), one T_cam_lidar: every view's edge points are
// matched to its own image's edges, and each iteration's normal equations sum the matches of all views (the
// outlier gate works per view, on its own residual spread); the coarse search scores all views' points.
// The statistics (matches, stages' match counts, residuals, direction spread) are over all views, and
// final_matches carry their view's index. A view without thermal edges or LiDAR edge points contributes
// nothing (the verdicts name the case where no view has any); one view is exactly the call above. Throws
// std::invalid_argument for no views, a null pointer, or a view whose image size is not the camera's.
ExtrinsicSolution solve_extrinsic(std::span<const ExtrinsicView> views, const camera::CameraIntrinsics& intrinsics,
                                  const Eigen::Isometry3d& initial_T_cam_lidar,
                                  const ExtrinsicSolverConfig& config = {});

// Rotation angle (deg) and translation (m) between an estimate and the truth; per axis in the camera frame.
struct PoseError {
  double rotation_deg = 0;
  double translation_m = 0;
  Eigen::Vector3d rotation_axis_deg = Eigen::Vector3d::Zero();  // rotation vector of est * truth^-1
  Eigen::Vector3d translation_axis_m = Eigen::Vector3d::Zero(); // est.t - truth.t
};
PoseError pose_error(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth);

}  // namespace thermolio::calib
