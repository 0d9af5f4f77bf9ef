// The acceptance rules one by one: figures that pass every rule, then each figure pushed past its limit
// alone must be refused by exactly one sentence that names it.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "clients/analyze/align/AlignmentAcceptance.hpp"

namespace thermolio::analyze::align {
namespace {

AlignmentFigures good_figures() {
  AlignmentFigures f;
  f.agreement.points = 1000;
  f.agreement.inliers = 700;
  f.agreement.overlap_fraction = 0.7;
  f.agreement.rmse_m = 0.015;
  f.agreement.fitness_m2 = 0.015 * 0.015;
  f.agreement.weakest_constraint = 0.1;
  f.agreement.weakest_direction = "y";
  f.structure.points = 200;
  f.structure.inliers = 160;
  f.structure.overlap_fraction = 0.8;
  f.structure_ratio = 0.8 / 0.7;
  f.tilt_deg = 0.4;
  f.refinement_turn_deg = 0.2;
  f.refinement_shift_m = 0.1;
  f.global_support = 600;
  f.runner_up_support = 200;
  f.peak_ratio = 3;
  FreeSpaceConflicts none;
  none.rays = 1000;
  none.cells = 5000;
  none.cells_observed = 4000;
  f.a_sees_through_b = none;
  f.b_sees_through_a = none;
  return f;
}

void expect_one_refusal(const AlignmentFigures& f, const std::string& naming) {
  const std::vector<std::string> why = refusal_reasons(f, AcceptanceConfig{});
  ASSERT_EQ(why.size(), 1u) << (why.empty() ? "none" : why.front());
  EXPECT_NE(why[0].find(naming), std::string::npos) << why[0];
}

TEST(AlignmentAcceptance, GoodFiguresPass) {
  EXPECT_TRUE(refusal_reasons(good_figures(), AcceptanceConfig{}).empty());
}

TEST(AlignmentAcceptance, EachFigureBeyondItsLimitIsRefusedByName) {
  AlignmentFigures f = good_figures();
  f.agreement.overlap_fraction = 0.2;
  expect_one_refusal(f, "overlap 0.200");
  f = good_figures();
  f.agreement.rmse_m = 0.05;
  expect_one_refusal(f, "RMSE 0.0500 m");
  f = good_figures();
  f.agreement.weakest_constraint = 0.004;
  expect_one_refusal(f, "along y");
  f = good_figures();
  f.structure_ratio = 0.4;
  expect_one_refusal(f, "structure (edges, corners, posts) lies on A's surface only 0.40 times");
  // Too few structure points to judge: no refusal from them.
  f.structure.points = 10;
  EXPECT_TRUE(refusal_reasons(f, AcceptanceConfig{}).empty());
  f = good_figures();
  f.tilt_deg = 2.5;
  expect_one_refusal(f, "tilt 2.50 deg");
  f = good_figures();
  f.refinement_turn_deg = 4;
  expect_one_refusal(f, "turned the global pose by 4.00 deg");
  f = good_figures();
  f.refinement_shift_m = 0.9;
  expect_one_refusal(f, "moved the global pose by 0.90 m");
  f = good_figures();
  f.peak_ratio = 1.05;
  expect_one_refusal(f, "ambiguous");
  f = good_figures();
  f.a_sees_through_b->conflict_fraction = 0.05;
  expect_one_refusal(f, "A's LiDAR saw through 0.050");
  f = good_figures();
  f.b_sees_through_a->conflict_fraction = 0.05;
  expect_one_refusal(f, "B's LiDAR saw through 0.050");
}

TEST(AlignmentAcceptance, NotANumberNeverPasses) {
  AlignmentFigures f = good_figures();
  f.agreement.overlap_fraction = std::numeric_limits<double>::quiet_NaN();
  expect_one_refusal(f, "overlap");
  f = good_figures();
  f.tilt_deg = std::numeric_limits<double>::quiet_NaN();
  expect_one_refusal(f, "tilt");
}

TEST(AlignmentAcceptance, WithoutTheFreeSpaceCheckTheOtherRulesDecide) {
  AlignmentFigures f = good_figures();
  f.a_sees_through_b.reset();
  f.b_sees_through_a.reset();
  EXPECT_TRUE(refusal_reasons(f, AcceptanceConfig{}).empty());
  // No runner-up at all: the peak ratio is infinite, which passes.
  f.runner_up_support = 0;
  f.peak_ratio = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(refusal_reasons(f, AcceptanceConfig{}).empty());
}

}  // namespace
}  // namespace thermolio::analyze::align
