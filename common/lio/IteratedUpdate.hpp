#pragma once
// The measurement update of the iterated error-state Kalman filter (FAST-LIO2 Sec. IV-C) with
// point-to-plane residuals against the voxel map.
//
// Each scan point q (LiDAR frame at the scan end) is put into the world with the current iterate,
// w = R (R_il q + t_il) + p; its k nearest map points give a plane (n, d) if they pass the fit's validity
// test; the residual is r = n.w + d. FAST-LIO's robust test keeps it only if s = 1 - 0.9 |r| / sqrt(|q_b|)
// exceeds plane_min_score (a residual must be small relative to the square root of the range: far points
// carry more angular error). Each iteration is one Gauss-Newton step on the MAP cost
//   sum r_i^2 / sigma^2 + |x ⊟ x_prior|^2_{P^-1}
// solved in the information form, (P^-1 + H^T R^-1 H) d = -H^T R^-1 r - P^-1 (x ⊟ x_prior), where
// H^T R^-1 H only fills the 6x6 pose block (12x12 with the extrinsic): the Kalman gain of the standard form
// without inverting a residual-sized matrix. The final covariance is (P^-1 + H^T R^-1 H)^-1.
//
// Degeneracy: the pose information per residual, with rotation scaled by the RMS range (so both parts are
// dimensionless, 0 .. 1), has an eigenvalue below degenerate_min_eigenvalue in a wall-only view (rotation
// about the wall's normal, translation within it) or a long corridor (translation along it). The step is
// not applied along such directions (solution remapping, Zhang et al. 2016): the state keeps the IMU's
// prediction there.
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/lio/LioConfig.hpp"
#include "common/lio/NavState.hpp"
#include "common/lio/PlaneFit.hpp"
#include "common/lio/VoxelMap.hpp"

namespace thermolio::lio {

struct UpdateReport {
  int iterations = 0;
  int residuals = 0;        // valid residuals of the last iteration
  bool converged = false;
  bool updated = false;     // false: too few residuals, the state is the prior
  double min_information_eigenvalue = 0;        // of the 6x6 pose part of H^T R^-1 H
  double normalised_min_eigenvalue = 0;         // the degeneracy measure (see above)
  bool degenerate = false;
  std::string weak_directions;                  // e.g. "translation along world (0.00, 1.00, 0.00)"
};

class IteratedUpdate {
 public:
  explicit IteratedUpdate(const LioConfig& config) : config_(config) {}
  // Updates x and P (in place) with the scan's points; the map is only read.
  UpdateReport update(NavState& x, ErrorCovariance& P, std::span<const Eigen::Vector3f> points_lidar,
                      const VoxelMap& map);

 private:
  struct Match {
    Plane plane;
    bool valid = false;
  };
  void associate(const NavState& x, std::span<const Eigen::Vector3f> points_lidar, const VoxelMap& map);

  LioConfig config_;
  std::vector<Match> matches_;
  std::vector<Eigen::Vector3f> neighbours_;
};

}  // namespace thermolio::lio
