#pragma once
// When a T_cam_lidar solved online is worth proposing (OnlineRefinementConfig's decision keys): its
// correction against the rig in force must stand out of the solve's own uncertainty, be large enough to
// matter, and be confirmed by the next solves. A rig that is already right yields corrections within the
// noise, so it is never changed (no drift); a wrong one yields the same significant correction solve after
// solve.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

#include "common/calib/extrinsic/ExtrinsicSolver.hpp"
#include "common/calib/online/OnlineRefinementConfig.hpp"

namespace thermolio::calib {

struct CorrectionTest {
  PoseError correction;  // solution against the rig in force (camera frame)
  Eigen::Vector3d rotation_sigma_deg = Eigen::Vector3d::Zero();  // per camera axis, from the covariance
  Eigen::Vector3d translation_sigma_m = Eigen::Vector3d::Zero();
  double max_sigmas = 0;  // the largest |correction| / sigma over the six axes
  bool significant = false;
};

// The correction of `solution` against `in_force` and whether it is significant (config's keys).
CorrectionTest test_correction(const ExtrinsicSolution& solution, const Eigen::Isometry3d& in_force,
                               const OnlineRefinementConfig& config);

class RefinementDecision {
 public:
  explicit RefinementDecision(const OnlineRefinementConfig& config) : config_(config) {}

  // One converged solve: true when it is the `confirmations`-th significant one in a row agreeing with the
  // ones before it. `why` says what was decided, for the status.
  bool feed(const ExtrinsicSolution& solution, const Eigen::Isometry3d& in_force, std::string& why);
  // A solve that failed, or a new rig in force: the run of confirmations starts over.
  void reset() { confirmed_ = 0; }
  int confirmed() const { return confirmed_; }

 private:
  const OnlineRefinementConfig& config_;
  int confirmed_ = 0;
  Eigen::Isometry3d last_ = Eigen::Isometry3d::Identity();
  Eigen::Matrix<double, 6, 6> last_covariance_ = Eigen::Matrix<double, 6, 6>::Zero();
};

}  // namespace thermolio::calib
