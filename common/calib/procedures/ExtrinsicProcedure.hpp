#pragma once
// The targetless LiDAR-thermal extrinsic calibration (paper §3.3) as one call: a static capture ->
// depth-continuous LiDAR edges (lidar_edges) and thermal edges -> the MLE solve of T_cam_lidar from an
// initial guess (extrinsic). thermolio-calib extrinsic and the daemon's on-rig solve of a calib-capture
// both run it.
#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "common/calib/capture/CaptureConfig.hpp"
#include "common/calib/capture/StaticCapture.hpp"
#include "common/calib/extrinsic/ExtrinsicSolver.hpp"
#include "common/calib/extrinsic/ThermalEdges.hpp"
#include "common/calib/lidar_edges/LidarEdge.hpp"
#include "common/calib/lidar_edges/LidarEdgeConfig.hpp"
#include "common/camera/CameraIntrinsics.hpp"
#include "common/config/Key.hpp"
#include "common/rig/RigCalibration.hpp"

namespace thermolio::calib {

// The stages' Configs, as thermolio-calib extrinsic exposes them: extrinsic.lidar_edges.*,
// extrinsic.thermal_edges.*, extrinsic.solver.*.
struct ExtrinsicProcedureConfig {
  LidarEdgeConfig lidar_edges = config::group(&lidar_edges, "lidar_edges");
  ThermalEdgeConfig thermal_edges = config::group(&thermal_edges, "thermal_edges");
  ExtrinsicSolverConfig solver = config::group(&solver, "solver");
  // Every stage's keys and rules; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
  void validate(const std::string& where = "extrinsic") const;
};

struct ExtrinsicProcedureResult {
  bool ok = false;
  std::string verdict;  // the solver's, or why no solve was possible (no planes, no edges)
  LidarEdges lidar;
  ThermalEdges thermal;
  ExtrinsicSolution solution;  // meaningful when the edges allowed a solve
};

// The coarse rotation search widens the basin to a few degrees, but on a scene with repeated structure it
// can also pick a neighbouring minimum from a start that was already inside the right basin. So with the
// coarse search on, the solve runs from the start both with and without it and keeps the result that
// explains more of the edges: the accepted one, then more matched edge points (2 % make a difference),
// then the lower RMS residual. Only the fit decides; no truth is involved.
ExtrinsicSolution solve_extrinsic_best(const LidarEdges& lidar, const ThermalEdges& thermal,
                                       const camera::CameraIntrinsics& intrinsics, const Eigen::Isometry3d& initial,
                                       const ExtrinsicSolverConfig& config);
// The same over several still positions (solve_extrinsic's multi-view form: all views' matches in one solve).
ExtrinsicSolution solve_extrinsic_best(std::span<const ExtrinsicView> views, const camera::CameraIntrinsics& intrinsics,
                                       const Eigen::Isometry3d& initial, const ExtrinsicSolverConfig& config);

// Edges of the capture, then solve_extrinsic_best from `initial`. Refusals (no planes, no thermal edges,
// the solver's verdicts) come back with ok = false; bad configuration throws as the stages do.
ExtrinsicProcedureResult run_extrinsic_procedure(const StaticCapture& capture,
                                                 const camera::CameraIntrinsics& intrinsics,
                                                 const Eigen::Isometry3d& initial,
                                                 const ExtrinsicProcedureConfig& config = {});

// A transform as the rig file writes it: {translation_m: [x, y, z], rotation_xyzw: [qx, qy, qz, qw]}.
nlohmann::json transform_json(const Eigen::Isometry3d& T);
// The solution's figures for a report: T_cam_lidar, 1-sigma per axis, matches, residuals, iterations.
nlohmann::json extrinsic_solution_json(const ExtrinsicSolution& solution);

}  // namespace thermolio::calib
