// The solve against the synthetic truth: it stays at the truth, converges from perturbed starts of 3 deg and
// 10 cm (with and without the coarse search), the noise model is at least as accurate as the unweighted
// baseline on noisy LiDAR points, the covariance is consistent, and bad input is refused with a verdict.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdio>
#include <numbers>

#include "SyntheticEdgeScene.hpp"
#include "common/calib/extrinsic/ExtrinsicSolver.hpp"

namespace thermolio::calib {
namespace {

void expect_within(const ExtrinsicSolution& solution, const Eigen::Isometry3d& truth, double rotation_deg,
                   double translation_m, const std::string& what) {
  const PoseError error = pose_error(solution.T_cam_lidar, truth);
  EXPECT_TRUE(solution.converged) << what << ": " << solution.verdict;
  EXPECT_LE(error.rotation_axis_deg.cwiseAbs().maxCoeff(), rotation_deg)
      << what << ": rotation error " << error.rotation_axis_deg.transpose() << " deg";
  EXPECT_LE(error.translation_axis_m.cwiseAbs().maxCoeff(), translation_m)
      << what << ": translation error " << error.translation_axis_m.transpose() << " m";
}

// The solver without the coarse rotation search: the synthetic scene's basin is wide enough, and the search
// (thousands of poses) dominates the run time of unoptimised sanitizer builds. CoarseSearchBringsAPoorStartIn
// runs it.
ExtrinsicSolverConfig without_coarse_search() {
  ExtrinsicSolverConfig config;
  config.coarse_search = false;
  return config;
}

const ThermalEdges& default_thermal_edges() {
  static const ThermalEdges edges = detect_thermal_edges(test::default_view().temperature_c);
  return edges;
}

TEST(PoseError, KnownOffsets) {
  const Eigen::Isometry3d truth = test::test_T_cam_lidar();
  Eigen::Matrix<double, 6, 1> delta;
  delta << 0.5 * std::numbers::pi / 180, 0, 0, 0.01, -0.02, 0;
  Eigen::Isometry3d estimate = Eigen::Isometry3d::Identity();
  estimate.linear() = Eigen::AngleAxisd(delta(0), Eigen::Vector3d::UnitX()).toRotationMatrix();
  estimate.translation() = delta.tail<3>();
  estimate = estimate * truth;
  const PoseError error = pose_error(estimate, truth);
  EXPECT_NEAR(error.rotation_deg, 0.5, 1e-9);
  EXPECT_NEAR(error.rotation_axis_deg.x(), 0.5, 1e-9);
  // The translation of Exp(delta) * T is R_delta t + delta_t.
  const Eigen::Vector3d expected_t = estimate.translation() - truth.translation();
  EXPECT_LT((error.translation_axis_m - expected_t).norm(), 1e-12);
}

TEST(ExtrinsicSolver, StaysAtTheTruth) {
  const auto& view = test::default_view();
  const auto solution = solve_extrinsic(view.lidar_edges, default_thermal_edges(), view.intrinsics, view.T_cam_lidar,
                                        without_coarse_search());
  expect_within(solution, view.T_cam_lidar, 0.03, 0.003, "from the truth");
  EXPECT_EQ(solution.verdict, "ok");
  EXPECT_GT(solution.matches, 300u);
  EXPECT_LT(solution.rms_residual_px, 0.5);
  EXPECT_LE(solution.median_residual_px, solution.rms_residual_px);
  EXPECT_EQ(solution.stages.size(), 4u);
  EXPECT_EQ(solution.final_matches.size(), solution.matches);
}

TEST(ExtrinsicSolver, ConvergesFromPerturbedStarts) {
  const auto& view = test::default_view();
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    const Eigen::Isometry3d start = test::perturbed(view.T_cam_lidar, 3.0, 0.10, seed);
    const auto solution =
        solve_extrinsic(view.lidar_edges, default_thermal_edges(), view.intrinsics, start, without_coarse_search());
    expect_within(solution, view.T_cam_lidar, 0.1, 0.01, "seed " + std::to_string(seed));
  }
}

// The target on the synthetic scene: 20 random initial errors of 3 deg and 10 cm, LiDAR points with
// the Livox noise (0.1 deg bearing, 2 cm range): >= 95 % within 0.1 deg and 1 cm per axis, for the noise
// model and for the baseline; prints the per-axis RMS and maximum errors (camera frame) like Fig. 5.
TEST(ExtrinsicSolver, TwentyNoisyStartsMeetTheTarget) {
  const auto& view = test::default_view();
  for (const bool noise_model : {true, false}) {
    ExtrinsicSolverConfig config = without_coarse_search();
    config.use_noise_model = noise_model;
    const int trials = 20;
    int within = 0;
    Eigen::Vector3d rotation_max = Eigen::Vector3d::Zero(), translation_max = Eigen::Vector3d::Zero();
    Eigen::Vector3d rotation_sq = Eigen::Vector3d::Zero(), translation_sq = Eigen::Vector3d::Zero();
    for (int trial = 1; trial <= trials; ++trial) {
      LidarEdges noisy = view.lidar_edges;
      test::add_lidar_noise(noisy, 0.0017, 0.02, 1000 + trial);
      const Eigen::Isometry3d start = test::perturbed(view.T_cam_lidar, 3.0, 0.10, trial);
      const auto solution = solve_extrinsic(noisy, default_thermal_edges(), view.intrinsics, start, config);
      const PoseError e = pose_error(solution.T_cam_lidar, view.T_cam_lidar);
      within += solution.converged && e.rotation_deg <= 0.1 && e.translation_axis_m.cwiseAbs().maxCoeff() <= 0.01;
      rotation_max = rotation_max.cwiseMax(e.rotation_axis_deg.cwiseAbs());
      translation_max = translation_max.cwiseMax(e.translation_axis_m.cwiseAbs());
      rotation_sq += e.rotation_axis_deg.cwiseAbs2();
      translation_sq += e.translation_axis_m.cwiseAbs2();
    }
    const Eigen::Vector3d rotation_rms = (rotation_sq / trials).cwiseSqrt();
    const Eigen::Vector3d translation_rms = (translation_sq / trials).cwiseSqrt();
    std::printf("%-11s %d/%d within 0.1 deg, 1 cm; rotation RMS %.3f %.3f %.3f max %.3f %.3f %.3f deg; "
                "translation RMS %.1f %.1f %.1f max %.1f %.1f %.1f mm\n",
                noise_model ? "noise model" : "baseline", within, trials, rotation_rms.x(), rotation_rms.y(),
                rotation_rms.z(), rotation_max.x(), rotation_max.y(), rotation_max.z(), 1e3 * translation_rms.x(),
                1e3 * translation_rms.y(), 1e3 * translation_rms.z(), 1e3 * translation_max.x(),
                1e3 * translation_max.y(), 1e3 * translation_max.z());
    EXPECT_GE(within, 19) << (noise_model ? "noise model" : "baseline");
  }
}

TEST(ExtrinsicSolver, CoarseSearchBringsAPoorStartIn) {
  const auto& view = test::default_view();
  ExtrinsicSolverConfig config;
  config.coarse_search = true;
  config.coarse_rotation_step_deg = 1.0;  // 2 x 729 poses (the default 0.5 deg grid is 8 times more)
  for (std::uint32_t seed = 11; seed <= 12; ++seed) {
    const Eigen::Isometry3d start = test::perturbed(view.T_cam_lidar, 3.0, 0.10, seed);
    const auto solution = solve_extrinsic(view.lidar_edges, default_thermal_edges(), view.intrinsics, start, config);
    expect_within(solution, view.T_cam_lidar, 0.1, 0.01, "coarse, seed " + std::to_string(seed));
    EXPECT_LT(solution.coarse_best_score_px, solution.coarse_initial_score_px);
  }
}

// The covariance states what sigma_I = 1.5 px per match implies (the synthetic edges are far cleaner, so
// the actual error is much smaller; its consistency with the actual error is checked on noisy input below).
TEST(ExtrinsicSolver, CovarianceIsPositiveDefiniteAndMatchesTheNoiseModel) {
  const auto& view = test::default_view();
  const auto solution = solve_extrinsic(view.lidar_edges, default_thermal_edges(), view.intrinsics, view.T_cam_lidar,
                                        without_coarse_search());
  ASSERT_TRUE(solution.converged);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(solution.covariance);
  EXPECT_GT(eigen.eigenvalues()(0), 0.0);
  const double rotation_sigma_deg = std::sqrt(solution.covariance.diagonal().head<3>().maxCoeff()) * 180 / std::numbers::pi;
  EXPECT_LT(rotation_sigma_deg, 0.3);
  EXPECT_GT(rotation_sigma_deg, 0.005);
  EXPECT_LT(std::sqrt(solution.covariance.diagonal().tail<3>().maxCoeff()), 0.03);
  // Clean data: residuals far below the modelled 1.5 px.
  EXPECT_LT(solution.normalised_rms, 0.5);
}

// Noisy LiDAR points (Eq. 7 noise, a camera 30 cm off the LiDAR so range noise shows as parallax on near
// points): the noise model weighs each residual by its variance; the baseline does not. Over several noise
// draws the noise model must not be worse, and its covariance must describe its actual error.
TEST(ExtrinsicSolver, NoiseModelIsAtLeastAsAccurateAsTheBaselineOnNoisyPoints) {
  const test::SyntheticScene scene = test::calibration_scene();
  const camera::CameraIntrinsics intrinsics = test::test_camera();
  const Eigen::Isometry3d truth = test::test_T_cam_lidar(Eigen::Vector3d(-0.05, -0.30, 0.10));
  const cv::Mat1f image = test::render_thermal(scene, intrinsics, truth, 3, 0.01, 21);
  const ThermalEdges thermal = detect_thermal_edges(image);
  const LidarEdges clean = test::scene_edges(scene, truth, 0.04);
  ExtrinsicSolverConfig weighted = without_coarse_search();
  weighted.noise.bearing_sigma_rad = 0.003;
  weighted.noise.range_sigma_m = 0.10;
  ExtrinsicSolverConfig baseline = weighted;
  baseline.use_noise_model = false;
  double sum_weighted = 0, sum_baseline = 0, sum_normalised2 = 0;
  const int trials = 4;
  for (int trial = 0; trial < trials; ++trial) {
    LidarEdges noisy = clean;
    test::add_lidar_noise(noisy, weighted.noise.bearing_sigma_rad, weighted.noise.range_sigma_m, 100 + trial);
    const Eigen::Isometry3d start = test::perturbed(truth, 2.0, 0.05, 200 + trial);
    const auto a = solve_extrinsic(noisy, thermal, intrinsics, start, weighted);
    const auto b = solve_extrinsic(noisy, thermal, intrinsics, start, baseline);
    ASSERT_TRUE(a.converged) << a.verdict;
    ASSERT_TRUE(b.converged) << b.verdict;
    const PoseError ea = pose_error(a.T_cam_lidar, truth), eb = pose_error(b.T_cam_lidar, truth);
    sum_weighted += ea.rotation_deg + 10 * ea.translation_m;  // 1 cm weighs as 0.1 deg
    sum_baseline += eb.rotation_deg + 10 * eb.translation_m;
    // Mahalanobis distance of the actual error under the reported covariance (6 dof).
    Eigen::Matrix<double, 6, 1> e;
    e << ea.rotation_axis_deg * std::numbers::pi / 180, ea.translation_axis_m;
    sum_normalised2 += e.dot(a.covariance.ldlt().solve(e));
  }
  std::printf("noisy LiDAR points, %d trials: mean error (deg + 10 x m) noise model %.4f, baseline %.4f; mean "
              "Mahalanobis^2 %.2f (6 dof)\n",
              trials, sum_weighted / trials, sum_baseline / trials, sum_normalised2 / trials);
  EXPECT_LE(sum_weighted, 1.05 * sum_baseline) << "noise model " << sum_weighted / trials << ", baseline "
                                                << sum_baseline / trials;
  // Chi-square with 6 dof has mean 6; allow a factor for the thermal-edge errors the model does not carry.
  EXPECT_LT(sum_normalised2 / trials, 6 * 10.0);
}

TEST(ExtrinsicSolverRefusals, NoThermalEdges) {
  const auto& view = test::default_view();
  const auto solution = solve_extrinsic(view.lidar_edges, ThermalEdges{}, view.intrinsics, view.T_cam_lidar);
  EXPECT_FALSE(solution.converged);
  EXPECT_EQ(solution.verdict.rfind("no thermal edges", 0), 0u) << solution.verdict;
}

TEST(ExtrinsicSolverRefusals, NoLidarEdges) {
  const auto& view = test::default_view();
  const auto solution = solve_extrinsic(LidarEdges{}, default_thermal_edges(), view.intrinsics, view.T_cam_lidar);
  EXPECT_FALSE(solution.converged);
  EXPECT_EQ(solution.verdict.rfind("no LiDAR edge points", 0), 0u) << solution.verdict;
}

TEST(ExtrinsicSolverRefusals, NoMatchesWhenTheGuessLooksAway) {
  const auto& view = test::default_view();
  // Turned 180 deg about the camera's vertical: every edge point lies behind the camera.
  Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
  away.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const auto solution =
      solve_extrinsic(view.lidar_edges, default_thermal_edges(), view.intrinsics, away * view.T_cam_lidar);
  EXPECT_FALSE(solution.converged);
  EXPECT_EQ(solution.verdict.rfind("no matches", 0), 0u) << solution.verdict;
}

TEST(ExtrinsicSolverRefusals, DegenerateWhenAllEdgesRunOneWay) {
  const test::SyntheticScene scene = test::vertical_edges_scene();
  const camera::CameraIntrinsics intrinsics = test::test_camera();
  const Eigen::Isometry3d truth = test::test_T_cam_lidar();
  const cv::Mat1f image = test::render_thermal(scene, intrinsics, truth, 2, 0.01, 5);
  const LidarEdges edges = test::scene_edges(scene, truth, 0.04, true);
  ASSERT_GT(edges.points.size(), 50u);
  const auto solution = solve_extrinsic(edges, detect_thermal_edges(image), intrinsics, truth, without_coarse_search());
  EXPECT_FALSE(solution.converged);
  EXPECT_EQ(solution.verdict.rfind("degenerate geometry", 0), 0u) << solution.verdict;
  std::printf("verdict: %s\n", solution.verdict.c_str());
  // The prior on the initial guess holds the unobserved directions: the estimate does not run off.
  const PoseError moved = pose_error(solution.T_cam_lidar, truth);
  EXPECT_LT(moved.rotation_deg, 0.5);
  EXPECT_LT(moved.translation_m, 0.05);
}

TEST(ExtrinsicSolverRefusals, PoorFitWhenTooFewPointsInViewMatch) {
  const auto& view = test::default_view();
  ExtrinsicSolverConfig config = without_coarse_search();
  config.min_match_fraction = 0.99;  // some edge points always lack a parallel thermal edge (corners)
  const auto solution = solve_extrinsic(view.lidar_edges, default_thermal_edges(), view.intrinsics, view.T_cam_lidar, config);
  EXPECT_FALSE(solution.converged);
  EXPECT_EQ(solution.verdict.rfind("poor fit", 0), 0u) << solution.verdict;
}

TEST(ExtrinsicSolverRefusals, DivergedWhenTheCorrectionExceedsTheLimit) {
  const auto& view = test::default_view();
  ExtrinsicSolverConfig config = without_coarse_search();
  config.max_correction_deg = 0.5;
  const auto solution = solve_extrinsic(view.lidar_edges, default_thermal_edges(), view.intrinsics,
                                        test::perturbed(view.T_cam_lidar, 3.0, 0.0, 3), config);
  EXPECT_FALSE(solution.converged);
  EXPECT_EQ(solution.verdict.rfind("diverged", 0), 0u) << solution.verdict;
}

TEST(ExtrinsicSolverRefusals, InvalidConfigNamesTheField) {
  const auto& view = test::default_view();
  ExtrinsicSolverConfig config;
  config.match_radius_px = {5, 10};
  try {
    solve_extrinsic(view.lidar_edges, default_thermal_edges(), view.intrinsics, view.T_cam_lidar, config);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("extrinsic.solver.match_radius_px"), std::string::npos) << e.what();
  }
  ThermalEdges small = default_thermal_edges();
  small.mask = cv::Mat1b(100, 100, uint8_t{0});
  try {
    solve_extrinsic(view.lidar_edges, small, view.intrinsics, view.T_cam_lidar);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("thermal_edges come from a 100x100 image"), std::string::npos) << e.what();
  }
  camera::CameraIntrinsics bad = view.intrinsics;
  bad.fx_px = -1;
  EXPECT_THROW(solve_extrinsic(view.lidar_edges, default_thermal_edges(), bad, view.T_cam_lidar), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib

namespace thermolio::calib {
namespace {

// Several still positions (ExtrinsicView): two views of which each alone only has edges running one way
// (degenerate, as in DegenerateWhenAllEdgesRunOneWay): the tall boxes' vertical edges, and the same boxes
// rolled by 50 deg about their own centres (the rig turned about its forward axis), their edges tilted. Only
// their matches summed in one solve constrain all six degrees of freedom.
TEST(ExtrinsicSolverViews, TwoDegenerateViewsTogetherConverge) {
  const camera::CameraIntrinsics intrinsics = test::test_camera();
  const Eigen::Isometry3d truth = test::test_T_cam_lidar();
  const test::SyntheticScene upright = test::vertical_edges_scene();
  test::SyntheticScene rolled = upright;
  const Eigen::Matrix3d roll = Eigen::AngleAxisd(50.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (test::SceneBox& box : rolled.boxes) box.pose.linear() = roll * box.pose.linear();

  const LidarEdges upright_edges = test::scene_edges(upright, truth, 0.04, true);
  const LidarEdges rolled_edges = test::scene_edges(rolled, truth, 0.04, false);
  // Keep the rolled boxes' long edges (along their rolled z axis), as only_vertical does upright.
  LidarEdges tilted;
  tilted.lines = rolled_edges.lines;
  for (const LidarEdgePoint& p : rolled_edges.points) {
    if (std::abs(p.direction.dot(roll * Eigen::Vector3d::UnitZ())) > 0.99) tilted.points.push_back(p);
  }
  ASSERT_GT(upright_edges.points.size(), 50u);
  ASSERT_GT(tilted.points.size(), 50u);
  const ThermalEdges upright_thermal = detect_thermal_edges(test::render_thermal(upright, intrinsics, truth, 2, 0.01, 7));
  const ThermalEdges rolled_thermal = detect_thermal_edges(test::render_thermal(rolled, intrinsics, truth, 2, 0.01, 8));

  const Eigen::Isometry3d start = test::perturbed(truth, 1.5, 0.05, 21);
  const auto upright_alone = solve_extrinsic(upright_edges, upright_thermal, intrinsics, start, without_coarse_search());
  const auto tilted_alone = solve_extrinsic(tilted, rolled_thermal, intrinsics, start, without_coarse_search());
  EXPECT_FALSE(upright_alone.converged) << upright_alone.verdict;
  EXPECT_FALSE(tilted_alone.converged) << tilted_alone.verdict;
  std::printf("alone: %s | %s\n", upright_alone.verdict.c_str(), tilted_alone.verdict.c_str());

  const std::vector<ExtrinsicView> views = {{&upright_edges, &upright_thermal}, {&tilted, &rolled_thermal}};
  const auto together = solve_extrinsic(views, intrinsics, start, without_coarse_search());
  expect_within(together, truth, 0.1, 0.01, "two views");
  std::size_t first = 0, second = 0;
  for (const EdgeMatch& m : together.final_matches) (m.view == 0 ? first : second)++;
  EXPECT_GT(first, 30u);
  EXPECT_GT(second, 30u);
  EXPECT_EQ(first + second, together.matches);
  std::printf("together: %zu + %zu matches, direction spread %.3f\n", first, second, together.direction_spread);
}

// Each view's points are matched to its own image only: a second view of the same scan with an image
// without edges adds nothing, and one view is exactly the single-view call.
TEST(ExtrinsicSolverViews, AViewWithoutEdgesAddsNothing) {
  const auto& view = test::default_view();
  const ThermalEdges none;
  const Eigen::Isometry3d start = test::perturbed(view.T_cam_lidar, 2.0, 0.05, 3);
  const auto single = solve_extrinsic(view.lidar_edges, default_thermal_edges(), view.intrinsics, start,
                                      without_coarse_search());
  const std::vector<ExtrinsicView> views = {{&view.lidar_edges, &default_thermal_edges()}, {&view.lidar_edges, &none}};
  const auto both = solve_extrinsic(views, view.intrinsics, start, without_coarse_search());
  ASSERT_TRUE(single.converged) << single.verdict;
  EXPECT_TRUE(both.converged) << both.verdict;
  EXPECT_EQ(both.matches, single.matches);
  EXPECT_LT(pose_error(both.T_cam_lidar, single.T_cam_lidar).rotation_deg, 1e-9);
  EXPECT_THROW(solve_extrinsic(std::vector<ExtrinsicView>{}, view.intrinsics, start), std::invalid_argument);
  EXPECT_THROW(solve_extrinsic(std::vector<ExtrinsicView>{{nullptr, &none}}, view.intrinsics, start),
               std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::calib
