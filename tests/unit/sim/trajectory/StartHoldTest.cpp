// start_hold_s: the rig rests at its first waypoint, then the planned path runs exactly as without the
// hold, delayed; the jitter during the hold is scaled and ramps up with exact derivatives; the keys are
// validated like the others.
#include <gtest/gtest.h>

#include "TrajectoryTestUtil.hpp"
#include "common/config/ConfigSchema.hpp"
#include "sim/sensors/ImuNoiseModel.hpp"
#include "sim/trajectory/SimulatedPath.hpp"

namespace thermolio::sim {
namespace {

const std::string& kBase = test::kFourWaypointWalkYaml;

TrajectoryConfig config(const std::string& extra) {
  return TrajectoryConfig::from_yaml(kBase + extra, "hold-test.yaml");
}

TEST(StartHold, StillOverTheHoldThenThePathDelayed) {
  TrajectoryConfig held = config("start_hold_s: 2.5\n");
  TrajectoryConfig plain = config("");
  for (TrajectoryConfig* c : {&held, &plain}) {  // no jitter or gait: the planned paths alone
    c->jitter.position_rms_m = c->jitter.attitude_rms_deg = 0;
    c->gait.vertical_amplitude_m = c->gait.lateral_amplitude_m = 0;
  }
  const SimulatedPath a(held), b(plain);
  EXPECT_NEAR(a.path_duration_s(), b.path_duration_s() + 2.5, 1e-9);
  EXPECT_NEAR(a.knot_times_s().front(), 2.5, 1e-12);
  const Eigen::Isometry3d start = b.pose_at(0);
  for (double t = -1; t <= 2.5; t += 0.01) {
    const TrajectorySample s = a.at(t);
    EXPECT_TRUE(s.T_world_body.isApprox(start, 1e-15)) << "t = " << t;
    EXPECT_EQ(s.velocity_world_m_s.norm(), 0.0);
    EXPECT_EQ(s.acceleration_world_m_s2.norm(), 0.0);
    EXPECT_EQ(s.angular_velocity_body_rad_s.norm(), 0.0);
    // At rest the accelerometer reads gravity alone.
    const Eigen::Vector3d f = s.T_world_body.linear().transpose() * Eigen::Vector3d(0, 0, kStandardGravity_m_s2);
    EXPECT_LT((s.specific_force_body_m_s2 - f).norm(), 1e-12);
  }
  for (double t = 0; t < b.path_duration_s() + 2; t += 0.173) {
    EXPECT_TRUE(a.pose_at(t + 2.5).isApprox(b.pose_at(t), 1e-12)) << "t = " << t;
  }
}

TEST(StartHold, JitterScaledDuringTheHoldAndRampedWithExactDerivatives) {
  const SimulatedPath still(config("start_hold_s: 2.0\n"));
  const SimulatedPath tremor(config("start_hold_s: 2.0\nstart_hold_jitter_scale: 0.1\n"));
  const SimulatedPath full(config(""));
  const Eigen::Isometry3d p0 = still.pose_at(0);
  for (double t = 0; t <= 2.0; t += 0.05) EXPECT_TRUE(still.pose_at(t).isApprox(p0, 1e-15));
  // With a scale of 0.1 the rig wanders a tenth of the full jitter (walk: 4 mm, 0.5 deg RMS per axis).
  const auto e = test::extremes(tremor, 0, 2.0, 0.005);
  const double wander = (e.max_position - e.min_position).maxCoeff();
  EXPECT_GT(wander, 1e-4);
  EXPECT_LT(wander, 0.1 * 8 * 0.004);
  EXPECT_LT(e.turn_rate_deg_s, 0.1 * full.jitter_turn_rate_bound_rad_s() * 180 / M_PI + 1e-9);
  EXPECT_GT(e.turn_rate_deg_s, 0.0);
  // Exact derivatives everywhere, across the hold's end and the ramp.
  for (double t = 0.013; t < 5.0; t += 0.0371) {
    test::expect_consistent_derivatives(tremor, t);
    test::expect_consistent_derivatives(still, t);
  }
  // Past the ramp, the jitter is the full one: tremor and full differ only by the delayed path.
  EXPECT_LE(test::extremes(tremor, 0, tremor.path_duration_s() + 2).turn_rate_deg_s, 60.0);
}

TEST(StartHold, LoopRepeatsThePathNotTheHold) {
  const std::string loop = R"(
kind: walk
start_time_of_day: "09:00"
start_hold_s: 3.0
after_end: loop
jitter: {position_rms_m: 0, attitude_rms_deg: 0}
gait: {vertical_amplitude_m: 0, lateral_amplitude_m: 0}
waypoints:
  - {position: [0, 0], yaw_deg: 0}
  - {position: [5, 0], yaw_deg: 90}
  - {position: [5, 5], yaw_deg: 180}
  - {position: [0, 0], yaw_deg: 360}
)";
  const SimulatedPath t(TrajectoryConfig::from_yaml(loop, "loop.yaml"));
  const double lap = t.path_duration_s() - 3.0;
  for (double s = 3.0; s < 3.0 + lap; s += 0.37) {
    const Eigen::Isometry3d a = t.pose_at(s), b = t.pose_at(s + lap), c = t.pose_at(s + 2 * lap);
    EXPECT_LT((a.translation() - b.translation()).norm(), 1e-9) << s;
    EXPECT_LT((a.translation() - c.translation()).norm(), 1e-9) << s;
    EXPECT_TRUE(a.linear().isApprox(b.linear(), 1e-9)) << s;
  }
}

TEST(StartHold, KeysAreValidated) {
  const auto refused = [](const std::string& extra, const std::string& key) {
    try {
      (void)TrajectoryConfig::from_yaml(kBase + extra, "t.yaml");
    } catch (const config::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
      return true;
    }
    return false;
  };
  EXPECT_TRUE(refused("start_hold_s: -1\n", "start_hold_s"));
  EXPECT_TRUE(refused("start_hold_s: 1000\n", "start_hold_s"));
  EXPECT_TRUE(refused("start_hold_s: [1]\n", "start_hold_s"));
  EXPECT_TRUE(refused("start_hold_s: 2\nstart_hold_jitter_scale: 1.5\n", "start_hold_jitter_scale"));
  EXPECT_TRUE(refused("start_hold_jitter_scale: 0.1\n", "start_hold_jitter_scale"));  // without a hold
  EXPECT_FALSE(refused("start_hold_s: 0\n", ""));
  const std::string hold = R"(
kind: hold
start_time_of_day: "09:00"
duration_s: 10
start_hold_s: 2
waypoints:
  - {position: [0, 0, 1.5], look_at: [10, 0, 1.5]}
)";
  EXPECT_THROW((void)TrajectoryConfig::from_yaml(hold, "h.yaml"), config::ConfigError);
}

}  // namespace
}  // namespace thermolio::sim
