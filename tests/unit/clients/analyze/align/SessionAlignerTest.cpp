// The whole alignment on synthetic scans with a known pose between the sessions: found to the millimetre,
// and refused where no geometry can fix it (a lone wall), where the sessions show different places, and
// where a map is too small.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "clients/analyze/align/PoseMath.hpp"
#include "clients/analyze/align/SessionAligner.hpp"
#include "tests/unit/clients/analyze/align/SyntheticScans.hpp"

namespace thermolio::analyze::align {
namespace {

using test::row;
using test::scan;
using test::yaw_pose;

// Session A started at (2, -8) facing +x, session B 6.4 m away and turned 35 deg.
const Eigen::Isometry3d kWorldFromA = yaw_pose(0, {2, -8, 0});
const Eigen::Isometry3d kWorldFromB = yaw_pose(35, {7, -4, 0.05});

bool mentions(const std::vector<std::string>& lines, const std::string& word) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const std::string& l) { return l.find(word) != std::string::npos; });
}

double rotation_error_deg(const Eigen::Isometry3d& x, const Eigen::Isometry3d& y) {
  return Eigen::AngleAxisd(x.linear().transpose() * y.linear()).angle() * kDegPerRad;
}

TEST(SessionAligner, FindsTheKnownPoseBetweenTwoScansOfOneCourtyard) {
  const test::SyntheticSession a = scan(test::courtyard(), row(2, -8, 5), kWorldFromA);
  test::ScanOptions other;
  other.seed = 2;
  const test::SyntheticSession b = scan(test::courtyard(), row(7, -4, 9), kWorldFromB, other);
  const AlignResult r =
      SessionAligner(AlignConfig{}).align({"A", a.voxels, &a.trajectory}, {"B", b.voxels, &b.trajectory});
  const Eigen::Isometry3d truth = kWorldFromA.inverse() * kWorldFromB;
  ASSERT_TRUE(r.trustworthy) << (r.refusals.empty() ? "" : r.refusals.front());
  EXPECT_LT((r.a_from_b.translation() - truth.translation()).norm(), 0.01);
  EXPECT_LT(rotation_error_deg(r.a_from_b, truth), 0.05);
  EXPECT_GT(r.figures.agreement.overlap_fraction, 0.5);
  EXPECT_LT(r.figures.agreement.rmse_m, 0.02);
  ASSERT_TRUE(r.figures.a_sees_through_b && r.figures.b_sees_through_a);
  EXPECT_GT(r.figures.a_sees_through_b->rays, 1000u);
  EXPECT_LT(r.figures.a_sees_through_b->conflict_fraction, 0.01);
  EXPECT_LT(r.figures.b_sees_through_a->conflict_fraction, 0.01);
  EXPECT_TRUE(r.warnings.empty());
  const std::vector<std::string> stages{"thin", "normals", "global", "gicp_coarse", "gicp_fine", "checks"};
  ASSERT_EQ(r.stages.size(), stages.size());
  for (std::size_t i = 0; i < stages.size(); ++i) EXPECT_EQ(r.stages[i].stage, stages[i]);

  // Without trajectories the free-space check cannot run: the pose still stands on the other checks, and a
  // warning says what was left out.
  const AlignResult bare =
      SessionAligner(AlignConfig{}).align({"A", a.voxels, nullptr}, {"B", b.voxels, nullptr});
  EXPECT_TRUE(bare.trustworthy);
  EXPECT_FALSE(bare.figures.a_sees_through_b.has_value());
  EXPECT_TRUE(mentions(bare.warnings, "free-space check skipped"));
}

TEST(SessionAligner, RefusesALoneWallItCannotPlaceAlongIt) {
  const test::SyntheticSession a = scan(test::long_wall(), row(2, -8, 5), kWorldFromA);
  const test::SyntheticSession b = scan(test::long_wall(), row(7, -4, 9), kWorldFromB);
  const AlignResult r =
      SessionAligner(AlignConfig{}).align({"A", a.voxels, &a.trajectory}, {"B", b.voxels, &b.trajectory});
  EXPECT_FALSE(r.trustworthy);
  ASSERT_FALSE(r.refusals.empty());
  // Ground and wall fit anywhere along the wall: whatever pose the search settled on, the inliers leave
  // that direction free.
  if (!r.hypotheses.empty()) {
    EXPECT_TRUE(mentions(r.refusals, "constraint")) << r.refusals.front();
    EXPECT_LT(r.figures.agreement.weakest_constraint, AlignConfig{}.accept.min_constraint);
  }
}

TEST(SessionAligner, RefusesScansOfTwoDifferentPlaces) {
  const test::SyntheticSession a = scan(test::courtyard(), row(2, -8, 5), kWorldFromA);
  const test::SyntheticSession b = scan(test::block_field(), row(7, -4, 9), kWorldFromB);
  const AlignResult r =
      SessionAligner(AlignConfig{}).align({"A", a.voxels, &a.trajectory}, {"B", b.voxels, &b.trajectory});
  EXPECT_FALSE(r.trustworthy);
  EXPECT_FALSE(r.refusals.empty());
}

TEST(SessionAligner, RefusesAMapTooSmallToRegister) {
  const test::SyntheticSession a = scan(test::courtyard(), row(2, -8, 5), kWorldFromA);
  const std::vector<fusion::VoxelRecord> few(a.voxels.begin(), a.voxels.begin() + 20);
  const AlignResult r = SessionAligner(AlignConfig{}).align({"A", a.voxels, nullptr}, {"tiny", few, nullptr});
  EXPECT_FALSE(r.trustworthy);
  ASSERT_EQ(r.refusals.size(), 1u);
  EXPECT_NE(r.refusals[0].find("session tiny: only"), std::string::npos) << r.refusals[0];
  EXPECT_TRUE(r.hypotheses.empty());
}

TEST(AlignConfig, RefusesLevelsInTheWrongOrder) {
  AlignConfig c;
  EXPECT_NO_THROW(c.validate());
  c.fine_leaf_m = c.coarse_leaf_m;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = AlignConfig{};
  c.accept.min_overlap_fraction = 1.5;
  try {
    c.validate();
    FAIL() << "min_overlap_fraction 1.5 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("accept.min_overlap_fraction"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace thermolio::analyze::align
