#include "common/calib/extrinsic/ExtrinsicSolver.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "common/calib/extrinsic/CoarseSearch.hpp"
#include "common/calib/extrinsic/LidarPointNoise.hpp"
#include "common/calib/extrinsic/PointToLineResidual.hpp"
#include "common/calib/extrinsic/ThermalEdgeIndex.hpp"
#include "common/camera/PinholeCamera.hpp"
#include "common/util/Percentile.hpp"

namespace thermolio::calib {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

std::string format(double value, int precision = 3) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(precision);
  out << value;
  return out.str();
}

// The linear system of one iteration over a fixed set of matches (Eq. 13 with Huber weights).
struct NormalEquations {
  Matrix6 information = Matrix6::Zero();  // J^T W J
  Vector6 gradient = Vector6::Zero();     // J^T W r
  double cost = 0;                        // sum of the Huber losses of r / sigma
  std::size_t used = 0;
};

class ResidualModel {
 public:
  ResidualModel(const LidarEdges& edges, const camera::PinholeCamera& camera, const ExtrinsicSolverConfig& config)
      : edges_(edges), camera_(camera), config_(config) {
    if (config.use_noise_model) {
      covariances_.reserve(edges.points.size());
      for (const auto& point : edges.points) {
        covariances_.push_back(lidar_point_covariance(point.point_m, config.noise));
      }
    }
  }

  // sigma_r^2 of Eq. 13 for one match: the LiDAR point noise along the line normal plus the pixel noise;
  // the baseline gives every residual the pixel variance alone.
  double variance(const PointToLineTerm& term, std::size_t point) const {
    const double pixel_var = config_.pixel_sigma_px * config_.pixel_sigma_px;
    if (!config_.use_noise_model) return pixel_var;
    return (term.jacobian_point * covariances_[point] * term.jacobian_point.transpose())(0, 0) + pixel_var;
  }

  NormalEquations build(const std::vector<EdgeMatch>& matches, const Eigen::Isometry3d& T, bool robust,
                        std::vector<double>* residuals = nullptr, std::vector<double>* normalised = nullptr) const {
    NormalEquations eq;
    const double h = config_.huber_threshold_sigma;
    for (const auto& match : matches) {
      const auto term = point_to_line_term(camera_, T, edges_.points[match.point].point_m, match.line_point_px,
                                           match.line_normal);
      if (!term) continue;
      const double var = variance(*term, match.point);
      const double e = std::abs(term->residual_px) / std::sqrt(var);
      double weight = 1.0 / var;
      if (robust && h > 0 && e > h) {
        weight *= h / e;
        eq.cost += h * (2.0 * e - h);
      } else {
        eq.cost += e * e;
      }
      eq.information += weight * term->jacobian_pose.transpose() * term->jacobian_pose;
      eq.gradient += weight * term->jacobian_pose.transpose() * term->residual_px;
      ++eq.used;
      if (residuals) residuals->push_back(term->residual_px);
      if (normalised) normalised->push_back(e);
    }
    return eq;
  }

  // Matches whose normalised residual |r| / sigma_r exceeds gate x 1.4826 x median (a robust 3-sigma rule
  // on the current residual spread, at the default gate of 5 a wide one) and the floor: a wrong association a wide match radius let in pulls
  // even with a Huber weight, and at a shrinking radius it is often the only thing left that does.
  std::vector<EdgeMatch> inliers(const std::vector<EdgeMatch>& matches, const Eigen::Isometry3d& T) const {
    if (config_.outlier_gate_mad <= 0 || matches.empty()) return matches;
    std::vector<double> normalised(matches.size(), std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < matches.size(); ++i) {
      const auto& match = matches[i];
      const auto term = point_to_line_term(camera_, T, edges_.points[match.point].point_m, match.line_point_px,
                                           match.line_normal);
      if (term) normalised[i] = std::abs(term->residual_px) / std::sqrt(variance(*term, match.point));
    }
    std::vector<double> reordered = normalised;
    const double median = util::percentile(reordered, 50, util::PercentileMethod::kNearest);
    const double gate = std::max(config_.outlier_gate_mad * 1.4826 * median, config_.outlier_floor_sigma);
    std::vector<EdgeMatch> kept;
    kept.reserve(matches.size());
    for (std::size_t i = 0; i < matches.size(); ++i) {
      if (normalised[i] <= gate) kept.push_back(matches[i]);
    }
    return kept;
  }

 private:
  const LidarEdges& edges_;
  const camera::PinholeCamera& camera_;
  const ExtrinsicSolverConfig& config_;
  std::vector<Eigen::Matrix3d> covariances_;
};

double median_abs(std::vector<double> values) {
  if (values.empty()) return 0;
  for (double& v : values) v = std::abs(v);
  return util::percentile(values, 50, util::PercentileMethod::kNearest);  // the upper median of an even count
}

// Smaller over larger eigenvalue of the mean n n^T of the matched line normals.
double direction_spread(const std::vector<EdgeMatch>& matches) {
  if (matches.empty()) return 0;
  Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();
  for (const auto& m : matches) moment += m.line_normal * m.line_normal.transpose();
  const Eigen::Vector2d eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(moment).eigenvalues();
  return eigenvalues(1) > 0 ? std::max(0.0, eigenvalues(0)) / eigenvalues(1) : 0;
}

// The CAD initial guess as a weak Gaussian prior on the pose: e = [rotation vector of R R0^T; t - R R0^T t0]
// (T T0^-1 in the parametrisation of Eq. 12), with the Jacobian of e(Exp(delta) T) at delta = 0 to first
// order. It keeps directions the edges leave unobserved where the rig's drawing put them instead of letting
// them run off, and is negligible against a few hundred matches in the observed ones.
void add_prior(NormalEquations& eq, const Eigen::Isometry3d& T, const Eigen::Isometry3d& T0,
               const ExtrinsicSolverConfig& config) {
  if (config.prior_rotation_sigma_deg <= 0 && config.prior_translation_sigma_m <= 0) return;
  const Eigen::Matrix3d dR = T.linear() * T0.linear().transpose();
  const Eigen::AngleAxisd angle_axis(dR);
  Vector6 e;
  e.head<3>() = angle_axis.axis() * angle_axis.angle();
  e.tail<3>() = T.translation() - dR * T0.translation();
  Matrix6 jacobian = Matrix6::Identity();
  const Eigen::Vector3d et = e.tail<3>();
  Eigen::Matrix3d skew_et;
  skew_et << 0, -et.z(), et.y(), et.z(), 0, -et.x(), -et.y(), et.x(), 0;
  jacobian.block<3, 3>(3, 0) = -skew_et;
  Vector6 weight = Vector6::Zero();
  if (config.prior_rotation_sigma_deg > 0) {
    weight.head<3>().setConstant(1.0 / std::pow(config.prior_rotation_sigma_deg / kDegPerRad, 2));
  }
  if (config.prior_translation_sigma_m > 0) {
    weight.tail<3>().setConstant(1.0 / std::pow(config.prior_translation_sigma_m, 2));
  }
  eq.information += jacobian.transpose() * weight.asDiagonal() * jacobian;
  eq.gradient += jacobian.transpose() * weight.asDiagonal() * e;
  eq.cost += e.dot(weight.asDiagonal() * e);
}

void add(NormalEquations& sum, const NormalEquations& part) {
  sum.information += part.information;
  sum.gradient += part.gradient;
  sum.cost += part.cost;
  sum.used += part.used;
}

void add(EdgeMatchStats& sum, const EdgeMatchStats& part) {
  sum.edge_points += part.edge_points;
  sum.projected += part.projected;
  sum.too_few_neighbours += part.too_few_neighbours;
  sum.not_collinear += part.not_collinear;
  sum.not_parallel += part.not_parallel;
  sum.matched += part.matched;
}

// One still position during the solve: its edges, their index and noise model, and its current matches.
struct ViewState {
  ViewState(const LidarEdges& lidar, const ThermalEdges& thermal, const camera::PinholeCamera& camera,
            const ExtrinsicSolverConfig& config)
      : edges(lidar), index(thermal), model(lidar, camera, config) {}
  const LidarEdges& edges;
  const ThermalEdgeIndex index;
  const ResidualModel model;
  std::vector<EdgeMatch> matches;
};

using Views = std::vector<std::unique_ptr<ViewState>>;

std::size_t match_count(const Views& views) {
  std::size_t n = 0;
  for (const auto& v : views) n += v->matches.size();
  return n;
}

// Data association of every view at T (the matches follow the estimate); the stats summed over the views.
void match_all(Views& views, const camera::PinholeCamera& camera, const Eigen::Isometry3d& T,
               const ExtrinsicSolverConfig& config, double radius, EdgeMatchStats& stats) {
  stats = EdgeMatchStats{};
  for (auto& v : views) {
    EdgeMatchStats part;
    v->matches = match_edges(v->edges, v->index, camera, T, config.matching, radius, &part);
    add(stats, part);
  }
}

void gate_all(Views& views, const Eigen::Isometry3d& T) {
  for (auto& v : views) v->matches = v->model.inliers(v->matches, T);
}

NormalEquations build_all(const Views& views, const Eigen::Isometry3d& T, bool robust,
                          std::vector<double>* residuals = nullptr, std::vector<double>* normalised = nullptr) {
  NormalEquations sum;
  for (const auto& v : views) add(sum, v->model.build(v->matches, T, robust, residuals, normalised));
  return sum;
}

}  // namespace

void ExtrinsicSolverConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  using config::refuse;
  if (match_radius_px.empty())
    refuse(where, "match_radius_px", match_radius_px, "must list at least one radius");
  for (std::size_t i = 1; i < match_radius_px.size(); ++i) {
    if (match_radius_px[i] > match_radius_px[i - 1]) {
      refuse(where, "match_radius_px", match_radius_px, "must not grow from stage to stage");
    }
  }
  // CoarseSearchConfig's limits, where the search runs: its grid is (2 range / step + 1)^3 poses.
  if (coarse_search && coarse_rotation_range_deg > 0) {
    if (coarse_rotation_range_deg > 30) {
      refuse(where, "coarse_rotation_range_deg", coarse_rotation_range_deg,
             "must be at most 30 with coarse_search");
    }
    if (coarse_rotation_range_deg / coarse_rotation_step_deg > 15) {
      refuse(where, "coarse_rotation_step_deg", coarse_rotation_step_deg,
             "must be at least coarse_rotation_range_deg / 15");
    }
  }
}

PoseError pose_error(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  PoseError error;
  const Eigen::AngleAxisd delta(estimate.linear() * truth.linear().transpose());
  error.rotation_axis_deg = delta.axis() * delta.angle() * kDegPerRad;
  error.rotation_deg = std::abs(delta.angle()) * kDegPerRad;
  error.translation_axis_m = estimate.translation() - truth.translation();
  error.translation_m = error.translation_axis_m.norm();
  return error;
}

ExtrinsicSolution solve_extrinsic(const LidarEdges& lidar_edges, const ThermalEdges& thermal_edges,
                                  const camera::CameraIntrinsics& intrinsics,
                                  const Eigen::Isometry3d& initial_T_cam_lidar, const ExtrinsicSolverConfig& config) {
  const ExtrinsicView view{&lidar_edges, &thermal_edges};
  return solve_extrinsic(std::span<const ExtrinsicView>(&view, 1), intrinsics, initial_T_cam_lidar, config);
}

ExtrinsicSolution solve_extrinsic(std::span<const ExtrinsicView> input, const camera::CameraIntrinsics& intrinsics,
                                  const Eigen::Isometry3d& initial_T_cam_lidar, const ExtrinsicSolverConfig& config) {
  config.validate();
  const camera::PinholeCamera camera(intrinsics);
  ExtrinsicSolution solution;
  solution.initial_T_cam_lidar = initial_T_cam_lidar;
  solution.T_cam_lidar = initial_T_cam_lidar;
  if (!initial_T_cam_lidar.matrix().allFinite()) {
    throw std::invalid_argument("solve_extrinsic: initial_T_cam_lidar is not finite");
  }
  if (input.empty()) throw std::invalid_argument("solve_extrinsic: no views");
  std::size_t thermal_pixels = 0, lidar_points = 0;
  std::vector<ExtrinsicView> usable;
  std::vector<std::size_t> usable_index;  // into input
  for (std::size_t i = 0; i < input.size(); ++i) {
    const ExtrinsicView& view = input[i];
    const std::string which = input.size() > 1 ? " of view " + std::to_string(i) : "";
    if (view.lidar_edges == nullptr || view.thermal_edges == nullptr) {
      throw std::invalid_argument("solve_extrinsic: the edges" + which + " are missing (null)");
    }
    const cv::Mat1b& mask = view.thermal_edges->mask;
    if (!mask.empty() && (mask.cols != intrinsics.width_px || mask.rows != intrinsics.height_px)) {
      throw std::invalid_argument("solve_extrinsic: thermal_edges" + which + " come from a " +
                                  std::to_string(mask.cols) + "x" + std::to_string(mask.rows) +
                                  " image, the camera is " + std::to_string(intrinsics.width_px) + "x" +
                                  std::to_string(intrinsics.height_px));
    }
    thermal_pixels += view.thermal_edges->pixels.size();
    lidar_points += view.lidar_edges->points.size();
    if (!view.thermal_edges->pixels.empty() && !view.lidar_edges->points.empty()) {
      usable.push_back(view);
      usable_index.push_back(i);
    }
  }
  if (thermal_pixels == 0) {
    solution.verdict = "no thermal edges: the thermal image shows no edge above the contrast threshold";
    return solution;
  }
  if (lidar_points == 0) {
    solution.verdict = "no LiDAR edge points: no depth-continuous edge was extracted from the scan";
    return solution;
  }
  if (usable.empty()) {
    solution.verdict = "no view has both thermal edges and LiDAR edge points";
    return solution;
  }

  Eigen::Isometry3d T = initial_T_cam_lidar;
  if (config.coarse_search && config.coarse_rotation_range_deg > 0) {
    CoarseSearchConfig coarse;
    coarse.rotation_range_deg = config.coarse_rotation_range_deg;
    coarse.rotation_step_deg = config.coarse_rotation_step_deg;
    coarse.refine_step_deg = config.coarse_rotation_step_deg / 4;
    coarse.truncation_px = config.match_radius_px.front();
    const auto result = coarse_rotation_search(usable, camera, T, coarse);
    T = result.T_cam_lidar;
    solution.coarse_initial_score_px = result.initial_score_px;
    solution.coarse_best_score_px = result.best_score_px;
  }

  Views views;
  for (const ExtrinsicView& view : usable) {
    views.push_back(std::make_unique<ViewState>(*view.lidar_edges, *view.thermal_edges, camera, config));
  }

  for (const double radius : config.match_radius_px) {
    ExtrinsicStage stage;
    stage.match_radius_px = radius;
    double lambda = 1e-4;
    for (int iteration = 0; iteration < config.max_iterations; ++iteration) {
      // Data association with the current estimate (the matches follow the estimate).
      match_all(views, camera, T, config, radius, stage.match_stats);
      ++stage.iterations;
      ++solution.iterations;
      if (match_count(views) < config.min_matches) break;
      gate_all(views, T);
      if (match_count(views) < config.min_matches) break;
      NormalEquations eq = build_all(views, T, true);
      add_prior(eq, T, initial_T_cam_lidar, config);
      // Levenberg-Marquardt around the MLE step of Eq. 13.
      bool accepted = false;
      Vector6 delta = Vector6::Zero();
      for (int attempt = 0; attempt < 12 && !accepted; ++attempt) {
        Matrix6 damped = eq.information;
        damped.diagonal() += lambda * eq.information.diagonal().cwiseMax(1e-9);
        delta = damped.ldlt().solve(-eq.gradient);
        if (!delta.allFinite()) break;
        const Eigen::Isometry3d candidate = apply_left_perturbation(delta, T);
        NormalEquations trial = build_all(views, candidate, true);
        add_prior(trial, candidate, initial_T_cam_lidar, config);
        if (trial.used == eq.used && trial.cost <= eq.cost) {
          T = candidate;
          accepted = true;
          lambda = std::max(lambda / 3.0, 1e-9);
        } else {
          lambda = std::min(lambda * 4.0, 1e6);
        }
      }
      if (!accepted ||
          (delta.head<3>().norm() < config.step_tolerance_rad && delta.tail<3>().norm() < config.step_tolerance_m)) {
        break;
      }
    }
    // The stage's statistics at its final estimate.
    match_all(views, camera, T, config, radius, stage.match_stats);
    const std::size_t associated = match_count(views);
    gate_all(views, T);
    stage.matches = match_count(views);
    stage.outliers = associated - stage.matches;
    std::vector<double> residuals;
    build_all(views, T, false, &residuals);
    double sum2 = 0;
    for (double r : residuals) sum2 += r * r;
    stage.rms_residual_px = residuals.empty() ? 0 : std::sqrt(sum2 / static_cast<double>(residuals.size()));
    solution.stages.push_back(stage);
    if (stage.matches < config.min_matches) {
      const auto& s = stage.match_stats;
      solution.T_cam_lidar = T;
      solution.verdict = "no matches: only " + std::to_string(stage.matches) + " of " +
                         std::to_string(s.edge_points) + " LiDAR edge points (" +
                         std::to_string(s.projected) + " inside the image) lie within " + format(radius, 1) +
                         " px of a parallel thermal edge (need " + std::to_string(config.min_matches) + "; " +
                         std::to_string(s.too_few_neighbours) + " without " +
                         std::to_string(config.matching.k_neighbours) + " edge pixels near, " +
                         std::to_string(s.not_collinear) + " not collinear, " +
                         std::to_string(s.not_parallel) + " not parallel)";
      return solution;
    }
  }

  std::vector<EdgeMatch> matches;
  for (std::size_t i = 0; i < views.size(); ++i) {
    for (EdgeMatch m : views[i]->matches) {
      m.view = usable_index[i];
      matches.push_back(m);
    }
  }
  solution.T_cam_lidar = T;
  solution.final_matches = matches;
  solution.matches = matches.size();
  std::vector<double> residuals, normalised;
  NormalEquations eq = build_all(views, T, false, &residuals, &normalised);
  solution.outliers = solution.stages.back().outliers;
  const Matrix6 data_information = eq.information;
  add_prior(eq, T, initial_T_cam_lidar, config);
  double sum2 = 0, sum_e2 = 0;
  for (double r : residuals) sum2 += r * r;
  for (double e : normalised) sum_e2 += e * e;
  const auto n = static_cast<double>(residuals.size());
  solution.rms_residual_px = std::sqrt(sum2 / n);
  solution.median_residual_px = median_abs(residuals);
  solution.normalised_rms = std::sqrt(sum_e2 / n);
  solution.direction_spread = direction_spread(matches);

  // Covariance: the inverse information of the MLE (Eq. 13, with the prior); for the baseline, whose
  // weights are not variances, scaled by the sample variance of the residuals. Singularity is judged on the
  // edges' information alone (the prior always makes the sum invertible).
  const Eigen::SelfAdjointEigenSolver<Matrix6> info(data_information);
  const bool invertible = info.eigenvalues()(0) > 1e-12 * std::max(1.0, info.eigenvalues()(5));
  if (invertible) {
    solution.covariance = eq.information.inverse();
    if (!config.use_noise_model) {
      const double dof = std::max(1.0, n - 6.0);
      solution.covariance *= (sum2 / dof) / (config.pixel_sigma_px * config.pixel_sigma_px);
    }
  }

  const PoseError moved = pose_error(T, initial_T_cam_lidar);
  if (!T.matrix().allFinite() || moved.rotation_deg > config.max_correction_deg ||
      moved.translation_m > config.max_correction_m) {
    solution.verdict = "diverged: the solve moved " + format(moved.rotation_deg, 2) + " deg and " +
                       format(moved.translation_m, 3) + " m from the initial guess (limits " +
                       format(config.max_correction_deg, 1) + " deg, " + format(config.max_correction_m, 2) + " m)";
    return solution;
  }
  const std::size_t in_view = solution.stages.back().match_stats.projected;
  const double fraction = in_view > 0 ? static_cast<double>(solution.matches) / static_cast<double>(in_view) : 0.0;
  if (fraction < config.min_match_fraction) {
    solution.verdict = "poor fit: only " + std::to_string(solution.matches) + " of the " + std::to_string(in_view) +
                       " LiDAR edge points in view (" + format(100 * fraction, 0) + " %) match a thermal edge within " +
                       format(config.match_radius_px.back(), 1) + " px (need " +
                       format(100 * config.min_match_fraction, 0) +
                       " %): the solve likely settled on wrong neighbouring edges; start closer or widen the "
                       "coarse search";
    return solution;
  }
  if (solution.direction_spread < config.min_direction_spread) {
    solution.verdict = "degenerate geometry: the matched edges run in one direction (direction spread " +
                       format(solution.direction_spread, 4) + " < " + format(config.min_direction_spread, 4) +
                       "); a rotation and a translation are unobservable: use a scene with edges in several "
                       "directions across the view";
    return solution;
  }
  if (!invertible) {
    solution.verdict = "degenerate geometry: the information matrix is singular";
    return solution;
  }
  const Eigen::Vector3d rotation_sigma_deg = solution.covariance.diagonal().head<3>().cwiseSqrt() * kDegPerRad;
  const Eigen::Vector3d translation_sigma_m = solution.covariance.diagonal().tail<3>().cwiseSqrt();
  if (rotation_sigma_deg.maxCoeff() > config.max_rotation_sigma_deg ||
      translation_sigma_m.maxCoeff() > config.max_translation_sigma_m) {
    solution.verdict = "degenerate geometry: the result is poorly constrained (sigma rotation " +
                       format(rotation_sigma_deg.maxCoeff(), 3) + " deg, translation " +
                       format(translation_sigma_m.maxCoeff(), 3) + " m; limits " +
                       format(config.max_rotation_sigma_deg, 3) + " deg, " +
                       format(config.max_translation_sigma_m, 3) + " m)";
    return solution;
  }
  solution.converged = true;
  solution.verdict = "ok";
  return solution;
}

}  // namespace thermolio::calib
