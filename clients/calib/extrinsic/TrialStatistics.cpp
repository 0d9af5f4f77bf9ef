#include "clients/calib/extrinsic/TrialStatistics.hpp"

#include <cmath>

namespace thermolio::calib_cli {
namespace {

nlohmann::json statistics_json(const AxisStatistics& s) {
  return {{"mean", axis_json(s.mean)},
          {"std", axis_json(s.std_dev)},
          {"rms", axis_json(s.rms)},
          {"max_abs", axis_json(s.max_abs)}};
}

}  // namespace

nlohmann::json axis_json(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

void TrialStatistics::add(bool solver_converged, const PoseScore& score) {
  accepted_.push_back(solver_converged);
  scores_.push_back(score);
}

std::size_t TrialStatistics::converged() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < scores_.size(); ++i) n += accepted_[i] && within_tolerance(scores_[i], tolerance_);
  return n;
}

AxisStatistics TrialStatistics::statistics(bool rotation) const {
  AxisStatistics s;
  std::size_t n = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < scores_.size(); ++i) {
    if (!accepted_[i]) continue;
    const Eigen::Vector3d e = rotation ? scores_[i].rotation_axis_deg : scores_[i].translation_axis_m;
    sum += e;
    sum2 += e.cwiseProduct(e);
    s.max_abs = s.max_abs.cwiseMax(e.cwiseAbs());
    ++n;
  }
  if (n == 0) return s;
  s.mean = sum / double(n);
  s.rms = (sum2 / double(n)).cwiseSqrt();
  const Eigen::Vector3d var = (sum2 / double(n) - s.mean.cwiseProduct(s.mean)).cwiseMax(0.0);
  s.std_dev = (var * (n > 1 ? double(n) / double(n - 1) : 1.0)).cwiseSqrt();
  return s;
}

AxisStatistics TrialStatistics::rotation_deg() const { return statistics(true); }
AxisStatistics TrialStatistics::translation_m() const { return statistics(false); }

nlohmann::json TrialStatistics::to_json() const {
  std::size_t accepted = 0;
  double max_rot = 0, max_trans = 0, max_trans_axis = 0;
  for (std::size_t i = 0; i < scores_.size(); ++i) {
    if (!accepted_[i]) continue;
    ++accepted;
    max_rot = std::max(max_rot, scores_[i].rotation_deg);
    max_trans = std::max(max_trans, scores_[i].translation_m);
    max_trans_axis = std::max(max_trans_axis, scores_[i].translation_axis_m.cwiseAbs().maxCoeff());
  }
  return {{"solver", solver_},
          {"trials", trials()},
          {"accepted", accepted},
          {"converged", converged()},
          {"convergence_rate", convergence_rate()},
          {"max_rotation_error_deg", max_rot},
          {"max_translation_error_m", max_trans},
          {"max_translation_axis_error_m", max_trans_axis},
          {"rotation_error_deg", statistics_json(rotation_deg())},
          {"translation_error_m", statistics_json(translation_m())}};
}

}  // namespace thermolio::calib_cli
