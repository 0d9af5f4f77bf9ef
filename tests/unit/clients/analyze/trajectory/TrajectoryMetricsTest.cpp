// ATE, RPE and end drift against analytic truth: an estimate that is the truth in another world frame
// (a known SE(3)) plus known noise; a pure constant drift whose RPE and end drift follow in closed form;
// a static start, where only the orientations fix the alignment.
#include <gtest/gtest.h>

#include <random>

#include "clients/analyze/trajectory/Evaluation.hpp"
#include "clients/analyze/trajectory/EvaluationReport.hpp"
#include "tests/unit/clients/analyze/trajectory/TestTrajectories.hpp"

namespace thermolio::analyze {
namespace {

using test::kEpochNs;

// The estimator's world seen from the truth's: any rigid transform.
Eigen::Isometry3d known_transform() {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = (Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(-0.15, Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(-4.0, 7.5, 0.8);
  return T;
}

StampedPose transformed(const Eigen::Isometry3d& T, const StampedPose& p) {
  return test::make_pose(p.stamp_ns, T * p.position_m, Eigen::Quaterniond(T.linear()) * p.orientation);
}

TEST(AbsoluteError, KnownTransformPlusNoiseGivesTheNoiseAndTheTransform) {
  const Trajectory truth = test::sample(test::lissajous, kEpochNs, 5'000'000, 120'000'000'000);
  const Eigen::Isometry3d T_est_truth = known_transform();
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  constexpr double kRotationNoiseDeg = 0.5;
  Trajectory estimate;
  double sum_sq = 0;
  // 10 Hz, between the truth's samples: the truth is interpolated; the estimate is the analytic pose.
  for (int64_t t = 2'300'000; t < 120'000'000'000; t += 100'000'000) {
    StampedPose p = transformed(T_est_truth, test::lissajous(kEpochNs + t));
    // One draw a statement: the order of a call's arguments' evaluation differs between compilers.
    Eigen::Vector3d n;
    for (int k = 0; k < 3; ++k) n[k] = noise(rng);
    sum_sq += n.squaredNorm();
    p.position_m += n;
    Eigen::Vector3d axis;
    for (int k = 0; k < 3; ++k) axis[k] = uniform(rng);
    axis.normalize();
    p.orientation = p.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(kRotationNoiseDeg * M_PI / 180, axis));
    estimate.push_back(p);
  }
  const double noise_rms_m = std::sqrt(sum_sq / static_cast<double>(estimate.size()));

  const TrajectoryEvaluation ev = evaluate_trajectory(estimate, truth, EvaluationConfig{}, "est", "truth");
  ASSERT_EQ(ev.association.poses.size(), estimate.size());
  EXPECT_EQ(ev.ate.alignment.method, AlignmentMethod::Positions);
  // Six fitted parameters over 3600 coordinates shrink the RMSE by ~0.1 %.
  EXPECT_NEAR(ev.ate.position_m.rmse, noise_rms_m, 0.005 * noise_rms_m);
  EXPECT_NEAR(ev.ate.rotation_deg.rmse, kRotationNoiseDeg, 0.01);
  const Eigen::Isometry3d residual = ev.ate.alignment.T_truth_estimate * T_est_truth;   // identity if recovered
  // The fitted rotation's standard error about axis k is noise / (sqrt(N) * r_k), r_k the rms distance of the
  // positions from that axis through their centroid (12 m x 6 m figure, 2 cm noise: about 0.01 deg in all).
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const StampedPose& p : estimate) mean += p.position_m;
  mean /= static_cast<double>(estimate.size());
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const StampedPose& p : estimate) spread += (p.position_m - mean) * (p.position_m - mean).transpose();
  spread /= static_cast<double>(estimate.size());
  double variance_rad2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double r2_m2 = spread.trace() - spread(k, k);
    variance_rad2 += 0.02 * 0.02 / (static_cast<double>(estimate.size()) * r2_m2);
  }
  const double standard_error_deg = std::sqrt(variance_rad2) * 180.0 / M_PI;
  EXPECT_LT(rotation_angle_deg(residual.linear()), 4.0 * standard_error_deg);
  EXPECT_GT(standard_error_deg, 0.001);  // the bound is a statistical one, not a loose constant
  EXPECT_LT(residual.translation().norm(), 0.003);
}

// Straight along x at 2 m/s, truth at 256 Hz, estimate at 8 Hz on every 32nd truth sample: every stamp,
// position and path length is a binary fraction, so the closed forms hold to rounding.
constexpr int64_t kTruthPeriodNs = 3'906'250;   // 1/256 s
constexpr double kSpeedMS = 2.0;
StampedPose straight(int64_t k) {
  const double t = static_cast<double>(k) / 256.0;
  return test::make_pose(kEpochNs + k * kTruthPeriodNs, Eigen::Vector3d(kSpeedMS * t, 0, 1.5),
                         Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ())));
}

TEST(RelativeErrorAndEndDrift, ConstantDriftGivesTheClosedForms) {
  constexpr int64_t kSamples = 30 * 256;   // 30 s, 60 m
  constexpr double kDriftMS = 0.02;        // sideways, 1 % of the speed
  Trajectory truth, estimate;
  for (int64_t k = 0; k <= kSamples; ++k) truth.push_back(straight(k));
  const Eigen::Isometry3d T_est_truth = known_transform();
  for (int64_t k = 0; k <= kSamples; k += 32) {
    StampedPose p = straight(k);
    p.position_m.y() += kDriftMS * static_cast<double>(k) / 256.0;
    estimate.push_back(transformed(T_est_truth, p));
  }
  const TrajectoryEvaluation ev = evaluate_trajectory(estimate, truth, EvaluationConfig{}, "est", "truth");
  ASSERT_EQ(ev.association.poses.size(), 241u);
  EXPECT_DOUBLE_EQ(ev.path_length_m, 60.0);
  EXPECT_DOUBLE_EQ(ev.duration_s, 30.0);
  ASSERT_EQ(ev.rpe.size(), 2u);
  // 1 m = 4 poses later, 10 m = 40 poses later; the error is the drift over that time.
  EXPECT_EQ(ev.rpe[0].segments, 241u - 4u);
  EXPECT_EQ(ev.rpe[1].segments, 241u - 40u);
  for (const RelativeError& r : ev.rpe) {
    EXPECT_NEAR(r.translation_mean_pct, 100 * kDriftMS / kSpeedMS, 1e-9) << r.segment_length_m;
    EXPECT_NEAR(r.translation_rmse_pct, 100 * kDriftMS / kSpeedMS, 1e-9) << r.segment_length_m;
    EXPECT_NEAR(r.rotation_mean_deg_per_m, 0.0, 1e-9) << r.segment_length_m;
  }
  // Aligned on the first 20 poses (2 s hold only 17 at 8 Hz): the offset removed is the mean drift over
  // them, kDrift * 9.5/8 s; what remains at 30 s is kDrift * (30 - 1.1875) s.
  EXPECT_EQ(ev.end_drift.alignment_poses, 20u);
  EXPECT_DOUBLE_EQ(ev.end_drift.alignment_span_s, 19.0 / 8.0);
  const double drift_m = kDriftMS * (30.0 - 9.5 / 8.0);
  EXPECT_NEAR(ev.end_drift.drift_m, drift_m, 1e-9);
  EXPECT_NEAR(ev.end_drift.drift_pct, 100 * drift_m / 60.0, 1e-9);
  const Eigen::Isometry3d residual = ev.end_drift.alignment.T_truth_estimate * T_est_truth;
  EXPECT_LT(rotation_angle_deg(residual.linear()), 1e-9);

  // A 2 s window that holds more than the minimum: 8 Hz over 4 s = 33 poses, mean 2 s.
  EvaluationConfig longer;
  longer.end_drift.alignment_window_s = 4.0;
  const TrajectoryEvaluation ev4 = evaluate_trajectory(estimate, truth, longer, "est", "truth");
  EXPECT_EQ(ev4.end_drift.alignment_poses, 33u);
  EXPECT_NEAR(ev4.end_drift.drift_m, kDriftMS * (30.0 - 2.0), 1e-9);
}

TEST(AbsoluteError, StaticStartAndStraightLineAlignOnOrientations) {
  // A static start then a straight line: the positions leave the rotation about the line undetermined.
  Trajectory truth, estimate;
  const Eigen::Isometry3d T_est_truth = known_transform();
  for (int64_t k = 0; k <= 256 * 10; ++k) {
    StampedPose p = straight(std::max<int64_t>(0, k - 512));
    p.stamp_ns = kEpochNs + k * kTruthPeriodNs;
    truth.push_back(p);
    if (k % 32 == 0) estimate.push_back(transformed(T_est_truth, p));
  }
  const TrajectoryEvaluation ev = evaluate_trajectory(estimate, truth, EvaluationConfig{}, "est", "truth");
  EXPECT_EQ(ev.ate.alignment.method, AlignmentMethod::Orientations);
  EXPECT_LT(ev.ate.position_m.max, 1e-9);
  EXPECT_LT(ev.ate.rotation_deg.max, 1e-6);
  const Eigen::Isometry3d residual = ev.ate.alignment.T_truth_estimate * T_est_truth;
  EXPECT_LT(rotation_angle_deg(residual.linear()), 1e-9);
  EXPECT_LT(residual.translation().norm(), 1e-9);
  EXPECT_LT(ev.end_drift.drift_m, 1e-9);
}

TEST(ErrorStatistics, AgainstHandComputedValues) {
  const ErrorStatistics even = error_statistics({3, 1, 2, 4});
  EXPECT_EQ(even.count, 4u);
  EXPECT_DOUBLE_EQ(even.mean, 2.5);
  EXPECT_DOUBLE_EQ(even.median, 2.5);
  EXPECT_DOUBLE_EQ(even.max, 4);
  EXPECT_DOUBLE_EQ(even.rmse, std::sqrt(30.0 / 4));
  const ErrorStatistics odd = error_statistics({5, 1, 9});
  EXPECT_DOUBLE_EQ(odd.median, 5);
  EXPECT_EQ(error_statistics({}).count, 0u);
}

TEST(Evaluation, NoOverlapIsABadInputNamingBothFiles) {
  const Trajectory truth = test::sample(test::lissajous, kEpochNs, 5'000'000, 1'000'000'000);
  const Trajectory later = test::sample(test::lissajous, kEpochNs + 5'000'000'000, 100'000'000, 1'000'000'000);
  try {
    evaluate_trajectory(later, truth, EvaluationConfig{}, "a/est.tum", "b/trajectory.tum");
    ADD_FAILURE() << "no error without overlap";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("a/est.tum: only 0 of 11 poses overlap the truth b/trajectory.tum"), std::string::npos) << m;
    EXPECT_NE(m.find("11 outside the truth"), std::string::npos) << m;
  }
}

TEST(EvaluationReport, JsonCarriesTheFiguresUnderTheDocumentedKeys) {
  const Trajectory truth = test::sample(test::lissajous, kEpochNs, 5'000'000, 20'000'000'000);
  Trajectory estimate = test::sample(test::lissajous, kEpochNs + 1'000'000, 100'000'000, 19'000'000'000);
  for (std::size_t i = 0; i < estimate.size(); ++i) estimate[i].position_m.z() += (i % 2 ? 0.01 : -0.01);
  EvaluationConfig config;
  config.rpe_segment_lengths_m = {1.0, 10.0, 1000.0};
  const TrajectoryEvaluation ev = evaluate_trajectory(estimate, truth, config, "est", "truth");
  const nlohmann::json j = evaluation_json(ev, {"run", "est.tum", "truth.tum"}, config);
  EXPECT_EQ(j.at("name"), "run");
  EXPECT_EQ(j.at("poses"), estimate.size());
  EXPECT_EQ(j.at("skipped"), 0u);
  EXPECT_DOUBLE_EQ(j.at("ate_rmse_m").get<double>(), ev.ate.position_m.rmse);
  EXPECT_NEAR(j.at("ate_rmse_m").get<double>(), 0.01, 1e-4);
  EXPECT_DOUBLE_EQ(j.at("rpe_1m_trans_pct").get<double>(), ev.rpe[0].translation_mean_pct);
  EXPECT_DOUBLE_EQ(j.at("rpe_10m_trans_pct").get<double>(), ev.rpe[1].translation_mean_pct);
  EXPECT_DOUBLE_EQ(j.at("end_drift_pct").get<double>(), ev.end_drift.drift_pct);
  EXPECT_DOUBLE_EQ(j.at("path_length_m").get<double>(), ev.path_length_m);
  EXPECT_EQ(j.at("rpe_1000m_segments"), 0u);                  // the path is some tens of metres
  EXPECT_TRUE(j.at("rpe_1000m_trans_pct").is_null());
  for (const char* key : {"ate_mean_m", "ate_median_m", "ate_max_m", "ate_rot_rmse_deg", "rpe_1m_rot_deg_per_m",
                          "rpe_10m_trans_rmse_pct", "rpe_10m_segments", "end_drift_m", "duration_s",
                          "alignment_translation_m", "alignment_quaternion_xyzw", "skipped_truth_gap"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  const std::string table = evaluation_table(ev, {"run", "est.tum", "truth.tum"}, config);
  EXPECT_NE(table.find("ATE position"), std::string::npos);
  EXPECT_NE(table.find("(true path shorter than 1000 m)"), std::string::npos);
}

}  // namespace
}  // namespace thermolio::analyze
