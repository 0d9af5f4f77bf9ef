// The drift the truth shows, split by the LIO's degenerate stretches: an estimate that slides 5 cm/s along x
// for 10 s inside a flagged stretch and 2 cm/s for 5 s outside any (an undetected degeneracy) against a
// straight 1 m/s truth; the figures are those of the injected slides.
#include <gtest/gtest.h>

#include "clients/analyze/trajectory/DegenerateDrift.hpp"
#include "tests/unit/clients/analyze/trajectory/TestTrajectories.hpp"

namespace thermolio::analyze {
namespace {

using test::kEpochNs;

// Extra x of the estimate at t seconds: 5 cm/s over 10..20 s, then 2 cm/s over 30..35 s.
double slide_m(double t) {
  double x = 0.05 * std::clamp(t - 10.0, 0.0, 10.0);
  x += 0.02 * std::clamp(t - 30.0, 0.0, 5.0);
  return x;
}

std::vector<AssociatedPose> poses() {
  std::vector<AssociatedPose> out;
  for (int i = 0; i <= 400; ++i) {  // 40 s at 10 Hz
    const double t = 0.1 * i;
    AssociatedPose p;
    p.stamp_ns = kEpochNs + int64_t(i) * 100'000'000;
    p.T_world_truth.translation() = Eigen::Vector3d(t, 0, 1.6);
    p.T_world_estimate.translation() = Eigen::Vector3d(t + slide_m(t), 0, 1.6);
    out.push_back(p);
  }
  return out;
}

TEST(DegenerateDrift, DriftInsideTheFlaggedStretchIsCaughtAndTheRestIsNot) {
  util::DegenerateStretch s;
  s.start_ns = kEpochNs + 10'000'000'000;
  s.end_ns = kEpochNs + 20'000'000'000;
  s.ended = true;
  const auto p = poses();
  const DegenerateDrift d = degenerate_drift(p, Alignment{}, {s}, 1.0);
  EXPECT_EQ(d.stretches, 1u);
  EXPECT_NEAR(d.degenerate_s, 10.0, 1e-9);
  EXPECT_EQ(d.windows, 40u);
  EXPECT_EQ(d.degenerate_windows, 10u);
  EXPECT_NEAR(d.drift_m, 0.5 + 0.1, 1e-9);        // everything that slid
  EXPECT_NEAR(d.degenerate_drift_m, 0.5, 1e-9);   // the flagged part
  EXPECT_NEAR(d.caught_fraction(), 0.5 / 0.6, 1e-9);
  EXPECT_NEAR(d.worst_tracking_drift_m_s, 0.02, 1e-9);  // the unreported slide, per second

  // Nothing flagged: nothing caught, and the fastest unreported drift is the 5 cm/s one.
  const DegenerateDrift none = degenerate_drift(p, Alignment{}, {}, 1.0);
  EXPECT_EQ(none.caught_fraction(), 0.0);
  EXPECT_NEAR(none.worst_tracking_drift_m_s, 0.05, 1e-9);
  // The alignment's rotation applies to the estimate's displacement: a turned frame drifts the same.
  Alignment turned;
  turned.T_truth_estimate.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  auto rotated = p;
  for (auto& q : rotated) q.T_world_estimate.translation() = turned.T_truth_estimate.linear().transpose() *
                                                             q.T_world_estimate.translation();
  EXPECT_NEAR(degenerate_drift(rotated, turned, {s}, 1.0).degenerate_drift_m, 0.5, 1e-9);
}

TEST(DegenerateDrift, TooFewPosesGiveZeros) {
  const DegenerateDrift d = degenerate_drift({}, Alignment{}, {}, 1.0);
  EXPECT_EQ(d.windows, 0u);
  EXPECT_EQ(d.drift_m, 0.0);
}

}  // namespace
}  // namespace thermolio::analyze
