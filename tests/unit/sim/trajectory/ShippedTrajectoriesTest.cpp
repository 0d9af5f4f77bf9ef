// The trajectory files shipped in sim/trajectories/: they load, keep physical limits, stay inside the
// region of their scene (helpers/GEOMETRY.md) and point the rig at what they are meant to inspect.
#include <gtest/gtest.h>

#include <optional>

#include "TrajectoryTestUtil.hpp"
#include "sim/trajectory/SimulatedPath.hpp"
#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::sim {
namespace {

using test::extremes;

std::string shipped(const std::string& name) {
  return SimulatedPath::file_for_name(name, thermolio::test::source_path("sim/trajectories"));
}

struct Box {
  Eigen::Vector3d lo, hi;
  bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
};

// Distance along the ray to the first hit of an axis-aligned box (slab test), if within max_range_m.
std::optional<double> ray_hits(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const Box& box,
                               double max_range_m) {
  double t0 = 0, t1 = max_range_m;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(dir[i]) < 1e-12) {
      if (origin[i] < box.lo[i] || origin[i] > box.hi[i]) return std::nullopt;
      continue;
    }
    double a = (box.lo[i] - origin[i]) / dir[i], b = (box.hi[i] - origin[i]) / dir[i];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

// Overpass geometry (GEOMETRY.md): the deck and the two piers (taken as 0.8 m thick walls under the deck).
const Box kDeck{{-1.5, -14, 5.0}, {1.5, 14, 5.6}};
const Box kPierSouth{{-1.5, -7.9, 0}, {1.5, -7.1, 5.0}};
const Box kPierNorth{{-1.5, 7.1, 0}, {1.5, 7.9, 5.0}};
// Hall facade: the wall x = 12 (a 0.3 m slab), y -18 .. 18, z 0 .. 9.
const Box kFacade{{12.0, -18, 0}, {12.3, 18, 9}};

// Fraction of samples in [t0, t1] whose optical axis (body x) hits one of the boxes within 25 m.
double fraction_looking_at(const SimulatedPath& t, double t0, double t1, const std::vector<Box>& boxes) {
  int hits = 0, count = 0;
  for (double s = t0; s <= t1; s += 0.05, ++count) {
    const Eigen::Isometry3d T = t.pose_at(s);
    const Eigen::Vector3d dir = T.linear() * Eigen::Vector3d::UnitX();
    for (const Box& b : boxes) {
      if (ray_hits(T.translation(), dir, b, 25.0)) {
        ++hits;
        break;
      }
    }
  }
  return static_cast<double>(hits) / count;
}

void expect_outside(const SimulatedPath& t, const std::vector<Box>& solids, double clearance_m) {
  for (double s = 0; s <= t.duration_s(); s += 0.05) {
    const Eigen::Vector3d p = t.pose_at(s).translation();
    for (const Box& b : solids) {
      const Box grown{b.lo.array() - clearance_m, b.hi.array() + clearance_m};
      ASSERT_FALSE(grown.contains(p))
          << "at t = " << s << " the rig is within " << clearance_m << " m of a solid";
    }
  }
}

void expect_consistent(const SimulatedPath& t) {
  for (double s = 0.031; s < t.duration_s() + 2; s += 0.377) test::expect_consistent_derivatives(t, s);
}

TEST(ShippedTrajectories, OverpassWalk) {
  const SimulatedPath walk = SimulatedPath::load_file(shipped("walk"));
  EXPECT_EQ(walk.config().scene, "overpass");
  EXPECT_EQ(walk.config().kind, TrajectoryKind::kWalk);
  EXPECT_GT(walk.duration_s(), 30.0);  // covers thermolio-sim --duration 30
  const auto e = extremes(walk, 0, walk.duration_s());
  EXPECT_LT(e.speed_m_s, 1.6);
  EXPECT_LE(e.turn_rate_deg_s, 60.0);
  EXPECT_LT(e.accel_m_s2, 3.5);
  // Along the road at y = -3, x from -15 to +15, eye height 1.6 m.
  EXPECT_TRUE((Box{{-15.5, -3.3, 1.5}, {15.5, -2.7, 1.7}}.contains(e.min_position)))
      << e.min_position.transpose();
  EXPECT_TRUE((Box{{-15.5, -3.3, 1.5}, {15.5, -2.7, 1.7}}.contains(e.max_position)))
      << e.max_position.transpose();
  EXPECT_LT(e.min_position.x(), -14.5);
  EXPECT_GT(e.max_position.x(), 14.5);
  // Most of the first 30 s, and much of the rest (not the turn at the far end), is spent looking at the deck
  // or a pier; looking along the road at eye height would hit neither.
  EXPECT_GT(fraction_looking_at(walk, 0, 30, {kDeck, kPierSouth, kPierNorth}), 0.65);
  EXPECT_GT(fraction_looking_at(walk, 0, walk.duration_s(), {kDeck, kPierSouth, kPierNorth}), 0.4);
  expect_consistent(walk);
}

TEST(ShippedTrajectories, OverpassHold) {
  const SimulatedPath hold = SimulatedPath::load_file(shipped("hold"));
  EXPECT_EQ(hold.config().kind, TrajectoryKind::kHold);
  EXPECT_DOUBLE_EQ(hold.duration_s(), 60.0);
  const auto e = extremes(hold, 0, 60, 0.02);
  EXPECT_LT((e.max_position - e.min_position).maxCoeff(), 0.005);
  EXPECT_LT(e.turn_rate_deg_s, 1.0);
  EXPECT_DOUBLE_EQ(fraction_looking_at(hold, 0, 60, {kDeck, kPierSouth, kPierNorth}), 1.0);
  // On the ground, off the road's centre, not under the deck.
  EXPECT_LT(e.max_position.z(), 2.0);
  EXPECT_LT(e.max_position.x(), -3.0);
  expect_consistent(hold);
}

TEST(ShippedTrajectories, OverpassDrone) {
  const SimulatedPath drone = SimulatedPath::load_file(shipped("drone"));
  EXPECT_EQ(drone.config().kind, TrajectoryKind::kDrone);
  EXPECT_GT(drone.duration_s(), 30.0);
  const auto e = extremes(drone, 0, drone.duration_s());
  EXPECT_LT(e.speed_m_s, 3.1);
  EXPECT_LE(e.turn_rate_deg_s, 45.0);
  EXPECT_LT(e.accel_m_s2, 2.5);
  // 6-8 m altitude along the deck's side (y -14 .. 14), clear of the tree row (x -8 .. 8) and the deck.
  EXPECT_GT(e.min_position.z(), 5.9);
  EXPECT_LT(e.max_position.z(), 8.1);
  EXPECT_LT(e.max_position.x(), -8.5);
  EXPECT_GT(e.min_position.y(), -14);
  EXPECT_LT(e.max_position.y(), 14);
  expect_outside(drone, {kDeck, kPierSouth, kPierNorth}, 3.0);
  EXPECT_GT(fraction_looking_at(drone, 0, drone.duration_s(), {kDeck}), 0.95);
  expect_consistent(drone);
}

TEST(ShippedTrajectories, HallWalk) {
  const SimulatedPath walk = SimulatedPath::load_file(shipped("hall-walk"));
  EXPECT_EQ(walk.config().scene, "hall");
  EXPECT_GT(walk.duration_s(), 30.0);
  const auto e = extremes(walk, 0, walk.duration_s());
  EXPECT_LT(e.speed_m_s, 1.6);
  EXPECT_LE(e.turn_rate_deg_s, 60.0);
  EXPECT_LT(e.accel_m_s2, 3.5);
  // Along y at x = 3 (GEOMETRY: x 2 .. 4), within the paving (y -20 .. 20), eye height.
  EXPECT_GT(e.min_position.x(), 2.0);
  EXPECT_LT(e.max_position.x(), 4.0);
  EXPECT_GT(e.min_position.y(), -20);
  EXPECT_LT(e.max_position.y(), 20);
  EXPECT_GT(e.min_position.z(), 1.5);
  EXPECT_LT(e.max_position.z(), 1.7);
  EXPECT_DOUBLE_EQ(fraction_looking_at(walk, 0, walk.duration_s(), {kFacade}), 1.0);
  expect_consistent(walk);
}

// The LIO benchmark sequences (tests/bench/lio): a 2 s still start, about 2 minutes, limits of a walk.
void expect_still_start(const SimulatedPath& t) {
  EXPECT_DOUBLE_EQ(t.config().start_hold_s, 2.0);
  const auto e = extremes(t, 0, 2.0, 0.005);
  // Held still with a little tremor (a tenth of the walk's jitter): < 2 mm, < 2 deg/s, < 0.3 m/s^2.
  EXPECT_LT((e.max_position - e.min_position).maxCoeff(), 0.002);
  EXPECT_LT(e.turn_rate_deg_s, 2.0);
  EXPECT_LT(e.accel_m_s2, 0.3);
  EXPECT_GT(t.at(4.0).velocity_world_m_s.norm(), 0.1);  // and then it goes
}

void expect_walk_limits(const SimulatedPath& t) {
  const auto e = extremes(t, 0, t.duration_s());
  EXPECT_LT(e.speed_m_s, 1.6);
  EXPECT_LE(e.turn_rate_deg_s, 60.0);
  EXPECT_LT(e.accel_m_s2, 3.5);
  EXPECT_GT(e.min_position.z(), 1.5);
  EXPECT_LT(e.max_position.z(), 1.7);
}

// Overpass solids the walker must keep clear of: piers, tree trunks (x = +-3.8, y = -8.5), stairs.
const Box kTrunkEast{{3.6, -8.7, 0}, {4.0, -8.3, 5}};
const Box kTrunkWest{{-4.0, -8.7, 0}, {-3.6, -8.3, 5}};
const Box kStairNorth{{-1.5, 13.0, 0}, {1.5, 23, 5.6}};
const Box kStairSouth{{-1.5, -23, 0}, {1.5, -13.0, 5.6}};

TEST(ShippedTrajectories, OverpassLoop) {
  const SimulatedPath loop = SimulatedPath::load_file(shipped("overpass-loop"));
  EXPECT_EQ(loop.config().scene, "overpass");
  EXPECT_EQ(loop.config().after_end, AfterEnd::kLoop);
  EXPECT_GT(loop.path_duration_s(), 110.0);
  EXPECT_LT(loop.path_duration_s(), 130.0);
  expect_still_start(loop);
  expect_walk_limits(loop);
  const auto e = extremes(loop, 0, loop.duration_s());
  EXPECT_LT(e.min_position.x(), -8.5);
  EXPECT_GT(e.max_position.x(), 8.5);
  EXPECT_LT(e.min_position.y(), -11.5);
  EXPECT_GT(e.max_position.y(), 11.5);
  expect_outside(loop, {kPierSouth, kPierNorth, kTrunkEast, kTrunkWest}, 1.0);
  expect_outside(loop, {kStairNorth, kStairSouth}, 0.5);  // under the deck just before the stairs start
  // Looking at the deck or a pier nearly all the time (the optical axis alone; the 70 deg field of view
  // sees more).
  EXPECT_GT(fraction_looking_at(loop, 0, loop.duration_s(), {kDeck, kPierSouth, kPierNorth}), 0.75);
  // A loop: the second lap is the first again.
  EXPECT_LT((loop.pose_at(5.0).translation() - loop.pose_at(5.0 + loop.path_duration_s() - 2.0).translation())
                .norm(),
            0.05);
  expect_consistent(loop);
}

TEST(ShippedTrajectories, HallLoop) {
  const SimulatedPath loop = SimulatedPath::load_file(shipped("hall-loop"));
  EXPECT_EQ(loop.config().scene, "hall");
  EXPECT_GT(loop.path_duration_s(), 110.0);
  EXPECT_LT(loop.path_duration_s(), 130.0);
  expect_still_start(loop);
  expect_walk_limits(loop);
  const auto e = extremes(loop, 0, loop.duration_s());
  // On the paving in front of the facade, >= 4 m from it, clear of the wings (|y| >= 18 for x >= 5).
  EXPECT_GT(e.min_position.x(), 1.5);
  EXPECT_LT(e.max_position.x(), 7.5);
  EXPECT_GT(e.min_position.y(), -12.5);
  EXPECT_LT(e.max_position.y(), 12.5);
  // Always facing the facade or a wing's inner face.
  const Box wing_north{{5, 18, 0}, {12.4, 26, 9}}, wing_south{{5, -26, 0}, {12.4, -18, 9}};
  EXPECT_DOUBLE_EQ(fraction_looking_at(loop, 0, loop.duration_s(), {kFacade, wing_north, wing_south}), 1.0);
  expect_consistent(loop);
}

TEST(ShippedTrajectories, FastTurns) {
  const SimulatedPath turns = SimulatedPath::load_file(shipped("fast-turns"));
  EXPECT_EQ(turns.config().scene, "overpass");
  EXPECT_GE(turns.duration_s(), 120.0);
  expect_still_start(turns);
  expect_walk_limits(turns);
  // Fast: over 50 deg/s in many swings, slow walking.
  int fast_swings = 0;
  bool in_fast = false;
  for (double s = 2; s < turns.duration_s(); s += 0.01) {
    const bool fast = turns.at(s).angular_velocity_body_rad_s.norm() * 180 / M_PI > 50.0;
    fast_swings += fast && !in_fast;
    in_fast = fast;
  }
  EXPECT_GT(fast_swings, 20);
  EXPECT_LT(extremes(turns, 0, turns.duration_s()).speed_m_s, 0.8);
  expect_outside(turns, {kPierSouth, kPierNorth, kTrunkEast, kTrunkWest}, 1.0);
  // The optical axis alone: swinging down it meets the road; the field of view (+-35 deg) keeps the deck or
  // a pier in it (test_sim_app_benchmark_views counts the returns).
  EXPECT_GT(fraction_looking_at(turns, 0, turns.duration_s(), {kDeck, kPierSouth, kPierNorth}), 0.3);
  expect_consistent(turns);
}

TEST(ShippedTrajectories, NamesMapToFiles) {
  EXPECT_EQ(SimulatedPath::file_for_name("walk", "/x"), "/x/walk.yaml");
  EXPECT_EQ(SimulatedPath::file_for_name("my/own.yaml", "/x"), "my/own.yaml");
  EXPECT_EQ(SimulatedPath::file_for_name("own.yaml", "/x"), "own.yaml");
  EXPECT_THROW(SimulatedPath::load_file(shipped("no-such-trajectory")), config::ConfigError);
}

}  // namespace
}  // namespace thermolio::sim
