#pragma once
// Figures of a set of calibration trials from random initial errors (the 20-trial target, the
// paper's Fig. 5): convergence rate and per-axis error statistics of one solver.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "clients/calib/extrinsic/PoseScore.hpp"

namespace thermolio::calib_cli {

struct AxisStatistics {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Vector3d std_dev = Eigen::Vector3d::Zero();
  Eigen::Vector3d rms = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_abs = Eigen::Vector3d::Zero();
};

// [x, y, z]: how the extrinsic reports write a per-axis figure.
nlohmann::json axis_json(const Eigen::Vector3d& v);

class TrialStatistics {
 public:
  explicit TrialStatistics(std::string solver, ConvergenceTolerance tolerance)
      : solver_(std::move(solver)), tolerance_(tolerance) {}

  // solver_converged: the solver accepted its result; score: its error against the truth.
  void add(bool solver_converged, const PoseScore& score);

  std::size_t trials() const { return scores_.size(); }
  std::size_t converged() const;  // accepted and within the tolerance
  double convergence_rate() const { return trials() ? double(converged()) / double(trials()) : 0.0; }
  // Over all trials the solver accepted (refused ones have no estimate worth averaging).
  AxisStatistics rotation_deg() const;
  AxisStatistics translation_m() const;

  nlohmann::json to_json() const;

 private:
  AxisStatistics statistics(bool rotation) const;

  std::string solver_;
  ConvergenceTolerance tolerance_;
  std::vector<bool> accepted_;
  std::vector<PoseScore> scores_;
};

}  // namespace thermolio::calib_cli
