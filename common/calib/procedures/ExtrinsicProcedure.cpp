#include "common/calib/procedures/ExtrinsicProcedure.hpp"

#include <spdlog/spdlog.h>

#include <numbers>

#include "common/calib/lidar_edges/LidarEdgeExtractor.hpp"

namespace thermolio::calib {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

}  // namespace

void ExtrinsicProcedureConfig::validate(const std::string& where) const {
  const std::string prefix = where.empty() ? "" : where + ".";
  lidar_edges.validate(prefix + "lidar_edges");
  thermal_edges.validate(prefix + "thermal_edges");
  solver.validate(prefix + "solver");
}

ExtrinsicSolution solve_extrinsic_best(const LidarEdges& lidar, const ThermalEdges& thermal,
                                       const camera::CameraIntrinsics& intrinsics, const Eigen::Isometry3d& initial,
                                       const ExtrinsicSolverConfig& config) {
  const ExtrinsicView view{&lidar, &thermal};
  return solve_extrinsic_best(std::span<const ExtrinsicView>(&view, 1), intrinsics, initial, config);
}

ExtrinsicSolution solve_extrinsic_best(std::span<const ExtrinsicView> views, const camera::CameraIntrinsics& intrinsics,
                                       const Eigen::Isometry3d& initial, const ExtrinsicSolverConfig& config) {
  ExtrinsicSolution coarse = solve_extrinsic(views, intrinsics, initial, config);
  if (!config.coarse_search) return coarse;
  ExtrinsicSolverConfig direct_config = config;
  direct_config.coarse_search = false;
  ExtrinsicSolution direct = solve_extrinsic(views, intrinsics, initial, direct_config);
  if (coarse.converged != direct.converged) return coarse.converged ? coarse : direct;
  const double more = 1.02;
  if (double(direct.matches) > more * double(coarse.matches)) return direct;
  if (double(coarse.matches) > more * double(direct.matches)) return coarse;
  return direct.rms_residual_px < coarse.rms_residual_px ? direct : coarse;
}

ExtrinsicProcedureResult run_extrinsic_procedure(const StaticCapture& capture,
                                                 const camera::CameraIntrinsics& intrinsics,
                                                 const Eigen::Isometry3d& initial,
                                                 const ExtrinsicProcedureConfig& config) {
  config.validate();
  ExtrinsicProcedureResult r;
  spdlog::info("extrinsic: LiDAR edges of {} points ...", capture.points_lidar_m.size());
  r.lidar = extract_lidar_edges(capture.points_lidar_m, config.lidar_edges);
  spdlog::info("extrinsic: {} planes, {} depth-continuous lines, {} edge points", r.lidar.plane_count,
               r.lidar.lines.size(), r.lidar.points.size());
  if (std::string verdict = lidar_edges_verdict(r.lidar); !verdict.empty()) {
    r.verdict = std::move(verdict);
    return r;
  }
  r.thermal = detect_thermal_edges(capture.temperature_c, config.thermal_edges);
  spdlog::info("extrinsic: {} thermal edge pixels", r.thermal.pixels.size());
  if (r.thermal.pixels.empty()) {
    r.verdict = "no thermal edges in the mean thermal image (no temperature contrast)";
    return r;
  }
  r.solution = solve_extrinsic_best(r.lidar, r.thermal, intrinsics, initial, config.solver);
  r.ok = r.solution.converged;
  r.verdict = r.solution.verdict;
  return r;
}

nlohmann::json transform_json(const Eigen::Isometry3d& T) {
  const Eigen::Quaterniond q(T.linear());
  return {{"translation_m", vec(T.translation())}, {"rotation_xyzw", {q.x(), q.y(), q.z(), q.w()}}};
}

nlohmann::json extrinsic_solution_json(const ExtrinsicSolution& s) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  const Eigen::Matrix<double, 6, 1> sigma = s.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  return {{"converged", s.converged},
          {"verdict", s.verdict},
          {"T_cam_lidar", transform_json(s.T_cam_lidar)},
          {"sigma_rotation_deg", vec(sigma.head<3>() * kDeg)},
          {"sigma_translation_m", vec(sigma.tail<3>())},
          {"matches", s.matches},
          {"rms_residual_px", s.rms_residual_px},
          {"median_residual_px", s.median_residual_px},
          {"normalised_rms", s.normalised_rms},
          {"iterations", s.iterations},
          {"direction_spread", s.direction_spread}};
}

}  // namespace thermolio::calib
