#include "common/calib/online/RefinementDecision.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <cmath>

#include "common/util/Angles.hpp"

namespace thermolio::calib {
CorrectionTest test_correction(const ExtrinsicSolution& solution, const Eigen::Isometry3d& in_force,
                               const OnlineRefinementConfig& config) {
  CorrectionTest t;
  t.correction = pose_error(solution.T_cam_lidar, in_force);
  for (int i = 0; i < 3; ++i) {
    t.rotation_sigma_deg[i] = std::sqrt(std::max(0.0, solution.covariance(i, i))) * util::kDegPerRad;
    t.translation_sigma_m[i] = std::sqrt(std::max(0.0, solution.covariance(3 + i, 3 + i)));
  }
  for (int i = 0; i < 3; ++i) {
    if (t.rotation_sigma_deg[i] > 0)
      t.max_sigmas =
          std::max(t.max_sigmas, std::abs(t.correction.rotation_axis_deg[i]) / t.rotation_sigma_deg[i]);
    if (t.translation_sigma_m[i] > 0)
      t.max_sigmas =
          std::max(t.max_sigmas, std::abs(t.correction.translation_axis_m[i]) / t.translation_sigma_m[i]);
  }
  const bool large =
      t.correction.rotation_deg >= config.min_change_deg || t.correction.translation_m >= config.min_change_m;
  t.significant = large && t.max_sigmas > config.significance_sigma;
  return t;
}

bool RefinementDecision::feed(const ExtrinsicSolution& solution, const Eigen::Isometry3d& in_force,
                              std::string& why) {
  const CorrectionTest t = test_correction(solution, in_force, config_);
  if (!t.significant) {
    why = fmt::format(
        "correction {:.3f} deg / {:.1f} mm is within the noise ({:.1f} sigma) or below "
        "{} deg / {} mm: the rig in force stands",
        t.correction.rotation_deg, t.correction.translation_m * 1e3, t.max_sigmas, config_.min_change_deg,
        config_.min_change_m * 1e3);
    confirmed_ = 0;
    return false;
  }
  if (confirmed_ > 0) {
    // Agreement with the previous significant solve, axis by axis, within agreement_sigma of the larger of
    // the two deviations (or the smallest change that matters).
    const PoseError d = pose_error(solution.T_cam_lidar, last_);
    bool agree = true;
    for (int i = 0; i < 3 && agree; ++i) {
      const double sr =
          std::sqrt(std::max(solution.covariance(i, i), last_covariance_(i, i))) * util::kDegPerRad;
      const double st =
          std::sqrt(std::max(solution.covariance(3 + i, 3 + i), last_covariance_(3 + i, 3 + i)));
      agree =
          std::abs(d.rotation_axis_deg[i]) <=
              std::max(config_.agreement_sigma * sr, config_.min_change_deg) &&
          std::abs(d.translation_axis_m[i]) <= std::max(config_.agreement_sigma * st, config_.min_change_m);
    }
    confirmed_ = agree ? confirmed_ + 1 : 1;
  } else {
    confirmed_ = 1;
  }
  last_ = solution.T_cam_lidar;
  last_covariance_ = solution.covariance;
  const bool propose = confirmed_ >= config_.confirmations;
  why = fmt::format("correction {:.3f} deg / {:.1f} mm ({:.1f} sigma), {} of {} confirming solves{}",
                    t.correction.rotation_deg, t.correction.translation_m * 1e3, t.max_sigmas, confirmed_,
                    config_.confirmations, propose ? ": proposed" : "");
  if (propose) confirmed_ = 0;
  return propose;
}

}  // namespace thermolio::calib
