// RefinementDecision: a correction within the solve's noise or below the smallest change that matters is
// never proposed (a right rig does not drift); a significant one is proposed only after `confirmations`
// solves that agree; a disagreeing solve starts the count again.
#include <gtest/gtest.h>

#include <cmath>

#include "common/calib/online/RefinementDecision.hpp"

namespace thermolio::calib {
namespace {

constexpr double kRad = M_PI / 180.0;

// A solution `deg` about the camera's y axis and `m` along x away from `base`, with 1-sigma `sigma_deg` and
// `sigma_m` per axis.
ExtrinsicSolution solution(const Eigen::Isometry3d& base, double deg, double m, double sigma_deg,
                           double sigma_m) {
  ExtrinsicSolution s;
  s.converged = true;
  s.T_cam_lidar = base;
  s.T_cam_lidar.linear() =
      Eigen::AngleAxisd(deg * kRad, Eigen::Vector3d::UnitY()).toRotationMatrix() * base.linear();
  s.T_cam_lidar.translation().x() += m;
  for (int i = 0; i < 3; ++i) {
    s.covariance(i, i) = std::pow(sigma_deg * kRad, 2);
    s.covariance(3 + i, 3 + i) = sigma_m * sigma_m;
  }
  return s;
}

Eigen::Isometry3d rig() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(-0.1, -0.03, 0.02);
  return T;
}

TEST(CorrectionTest, MeasuresTheCorrectionInSigmasPerAxis) {
  OnlineRefinementConfig config;
  const CorrectionTest t = test_correction(solution(rig(), 0.9, 0.0, 0.03, 0.001), rig(), config);
  EXPECT_NEAR(t.correction.rotation_deg, 0.9, 1e-9);
  EXPECT_NEAR(t.correction.rotation_axis_deg.y(), 0.9, 1e-9);
  EXPECT_NEAR(t.rotation_sigma_deg.y(), 0.03, 1e-12);
  EXPECT_NEAR(t.max_sigmas, 30.0, 1e-6);
  EXPECT_TRUE(t.significant);
}

TEST(RefinementDecision, ARightRigIsNeverChanged) {
  OnlineRefinementConfig config;
  RefinementDecision d(config);
  std::string why;
  // Within the noise (2 sigma), solve after solve.
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(d.feed(solution(rig(), 0.06, 0.0, 0.03, 0.001), rig(), why));
  EXPECT_NE(why.find("within the noise"), std::string::npos) << why;
  // Many sigmas, but below min_change_deg / min_change_m: not worth a new revision.
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(d.feed(solution(rig(), 0.05, 0.002, 0.001, 0.0001), rig(), why));
  EXPECT_EQ(d.confirmed(), 0);
}

TEST(RefinementDecision, ASignificantCorrectionIsProposedOnceConfirmed) {
  OnlineRefinementConfig config;
  config.confirmations = 3;
  RefinementDecision d(config);
  std::string why;
  EXPECT_FALSE(d.feed(solution(rig(), 1.0, 0.0, 0.02, 0.001), rig(), why));
  EXPECT_FALSE(d.feed(solution(rig(), 1.02, 0.0, 0.02, 0.001), rig(), why));
  EXPECT_EQ(d.confirmed(), 2);
  EXPECT_TRUE(d.feed(solution(rig(), 0.99, 0.0, 0.02, 0.001), rig(), why));
  EXPECT_NE(why.find("proposed"), std::string::npos) << why;
  EXPECT_EQ(d.confirmed(), 0) << "the count starts again after a proposal";
}

TEST(RefinementDecision, ADisagreeingSolveStartsTheCountAgain) {
  OnlineRefinementConfig config;
  config.confirmations = 2;
  RefinementDecision d(config);
  std::string why;
  EXPECT_FALSE(d.feed(solution(rig(), 1.0, 0.0, 0.02, 0.001), rig(), why));
  // 0.5 deg away from the first: far outside 3 sigma (0.06 deg) and min_change_deg.
  EXPECT_FALSE(d.feed(solution(rig(), 1.5, 0.0, 0.02, 0.001), rig(), why));
  EXPECT_EQ(d.confirmed(), 1);
  EXPECT_TRUE(d.feed(solution(rig(), 1.5, 0.0, 0.02, 0.001), rig(), why));
  // A refused solve in between (reset) also breaks a run.
  EXPECT_FALSE(d.feed(solution(rig(), 1.0, 0.0, 0.02, 0.001), rig(), why));
  d.reset();
  EXPECT_FALSE(d.feed(solution(rig(), 1.0, 0.0, 0.02, 0.001), rig(), why));
}

TEST(OnlineRefinementConfig, RulesAcrossKeysNameTheKey) {
  OnlineRefinementConfig config;
  EXPECT_NO_THROW(config.validate());
  config.min_views = config.window_views + 1;
  try {
    config.validate();
    FAIL() << "min_views above window_views was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("calibration.online.min_views"), std::string::npos) << e.what();
  }
  config = OnlineRefinementConfig{};
  config.solver.match_radius_px = {5, 10};
  EXPECT_THROW(config.validate(), std::invalid_argument) << "the solver's own rules hold online";
}

}  // namespace
}  // namespace thermolio::calib
