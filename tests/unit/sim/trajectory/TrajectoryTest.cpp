#include <gtest/gtest.h>

#include <numbers>

#include "TrajectoryTestUtil.hpp"
#include "sim/trajectory/PoseTable.hpp"
#include "sim/trajectory/SimulatedPath.hpp"

namespace thermolio::sim {
namespace {

using test::expect_consistent_derivatives;
using test::extremes;
constexpr double kDeg = std::numbers::pi / 180.0;

SimulatedPath from_yaml(const std::string& text) {
  return SimulatedPath(TrajectoryConfig::from_yaml(text, "test.yaml"));
}

const std::string kWalk = test::kFourWaypointWalkYaml + "  - {position: [0, 2], look_at: [-5, -5, 3]}\n";

TEST(Trajectory, WalkDerivativesMatchFiniteDifferencesOfThePose) {
  const SimulatedPath walk = from_yaml(kWalk);
  ASSERT_GT(walk.path_duration_s(), 15.0);
  // Many times, including ones beside the knots (where the pieces meet) and past the end.
  for (double t = 0.013; t < walk.path_duration_s() + 3; t += 0.0917) expect_consistent_derivatives(walk, t);
  for (double knot : walk.knot_times_s()) {
    expect_consistent_derivatives(walk, knot + 3e-4);
    expect_consistent_derivatives(walk, knot - 3e-4);
  }
}

TEST(Trajectory, WalkKeepsItsLimits) {
  const SimulatedPath walk = from_yaml(kWalk);
  const auto e = extremes(walk, -1, walk.path_duration_s() + 2);
  // Planned path <= 1.4 m/s; gait and jitter add a few cm/s.
  EXPECT_LT(e.speed_m_s, 1.55);
  EXPECT_GT(e.speed_m_s, 0.9);  // it does walk at about 1 m/s
  EXPECT_LE(e.turn_rate_deg_s, 60.0);
  EXPECT_GT(e.turn_rate_deg_s, 20.0);
  EXPECT_LT(e.accel_m_s2, 3.5);
  EXPECT_LE(e.accel_m_s2, walk.config().motion.max_accel_m_s2 + walk.disturbance_accel_bound_m_s2());
  // Eye height 1.6 m with 1 cm bob and mm jitter.
  EXPECT_GT(e.min_position.z(), 1.55);
  EXPECT_LT(e.max_position.z(), 1.65);
}

TEST(Trajectory, WalkBobsAtTheStepFrequencyWhileWalking) {
  TrajectoryConfig c = TrajectoryConfig::from_yaml(kWalk, "t");
  c.jitter.position_rms_m = 0;
  c.jitter.attitude_rms_deg = 0;
  const SimulatedPath walk(c);
  // Mid-leg (walking at ~1 m/s): z - 1.6 oscillates with ~1 cm amplitude at 1.8 Hz. Project onto the
  // step-frequency sinusoids over whole periods.
  const double f = c.gait.step_frequency_hz, t0 = walk.knot_times_s()[1] - 1.0;
  double s = 0, k = 0, n = 0;
  const double periods = 3.0 / f;
  for (double t = t0; t < t0 + periods; t += 0.001, ++n) {
    const double dz = walk.pose_at(t).translation().z() - 1.6;
    s += dz * std::sin(2 * M_PI * f * t);
    k += dz * std::cos(2 * M_PI * f * t);
  }
  const double amplitude = 2.0 * std::hypot(s, k) / n;
  EXPECT_NEAR(amplitude, 0.01, 0.002);
  // At rest after the end: no bob, no sway, exactly still.
  const Eigen::Isometry3d end = walk.pose_at(walk.path_duration_s());
  EXPECT_TRUE(walk.pose_at(walk.path_duration_s() + 7.3).isApprox(end, 1e-12));
  EXPECT_NEAR(end.translation().z(), 1.6, 1e-12);
  EXPECT_LT(walk.at(walk.path_duration_s() + 1).velocity_world_m_s.norm(), 1e-12);
}

TEST(Trajectory, LooksAtItsTargetsAtWaypoints) {
  TrajectoryConfig c = TrajectoryConfig::from_yaml(kWalk, "t");
  c.jitter = {0, 0, 0.2, 3.0, 6};
  c.gait.vertical_amplitude_m = c.gait.lateral_amplitude_m = 0;
  const SimulatedPath walk(c);
  // Waypoint 0 at t = 0 looks at (10, 5, 5) from (0, 0, 1.6).
  const Eigen::Isometry3d T0 = walk.pose_at(0);
  const Eigen::Vector3d to_target = (Eigen::Vector3d(10, 5, 5) - T0.translation()).normalized();
  EXPECT_NEAR((T0.linear() * Eigen::Vector3d::UnitX()).dot(to_target), 1.0, 1e-12);
  // Body y stays horizontal (no roll without jitter).
  EXPECT_NEAR((T0.linear() * Eigen::Vector3d::UnitY()).z(), 0.0, 1e-12);
  // Waypoint 3 (4, 6) at the knot after the dwell: yaw 200 deg, pitch 10 deg down.
  const double t3 = walk.knot_times_s()[4];
  const Eigen::Vector3d x3 = walk.pose_at(t3).linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(std::atan2(x3.y(), x3.x()), (200.0 - 360.0) * kDeg, 1e-9);
  EXPECT_NEAR(std::asin(-x3.z()), 10 * kDeg, 1e-9);
  EXPECT_TRUE(walk.pose_at(t3).translation().isApprox(Eigen::Vector3d(4, 6, 1.6), 1e-12));
}

TEST(Trajectory, TurnsOnTheSpotWithinTheTurnRate) {
  // Walk out and back: the 180 deg turn happens during the stop and takes at least pi / max rate.
  const SimulatedPath walk = from_yaml(R"(
kind: walk
start_time_of_day: 12
jitter: {attitude_rms_deg: 0.0}
waypoints:
  - {position: [0, 0]}
  - {position: [5, 0], dwell_s: 0}
  - {position: [0, 0]}
)");
  const auto& knots = walk.knot_times_s();
  ASSERT_EQ(knots.size(), 3u);
  const auto e = extremes(walk, 0, walk.path_duration_s());
  EXPECT_LE(e.turn_rate_deg_s, 60.0);
  EXPECT_GT(e.turn_rate_deg_s, 40.0);  // the limit is what stretched the timing
  const Eigen::Vector3d x_out = walk.pose_at(0).linear() * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d x_back = walk.pose_at(walk.path_duration_s()).linear() * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(x_out.x(), 1.0, 1e-9);
  EXPECT_NEAR(x_back.x(), -1.0, 1e-9);
  for (double t = 0.01; t < walk.path_duration_s(); t += 0.173) expect_consistent_derivatives(walk, t);
}

TEST(Trajectory, HoldIsStillWithoutTremorAndMeasuresGravity) {
  const SimulatedPath hold = from_yaml(R"(
kind: hold
start_time_of_day: "16:01"
duration_s: 30
jitter: {position_rms_m: 0, attitude_rms_deg: 0}
waypoints:
  - {position: [1, 2, 1.5], look_at: [11, 2, 1.5]}
)");
  EXPECT_DOUBLE_EQ(hold.duration_s(), 30.0);
  EXPECT_NEAR(hold.start_time_of_day_h(), 16.0 + 1.0 / 60, 1e-12);
  EXPECT_NEAR(hold.time_of_day_h(3600), 17.0 + 1.0 / 60, 1e-12);
  for (double t : {0.0, 5.0, 29.0, 100.0}) {
    const TrajectorySample s = hold.at(t);
    EXPECT_TRUE(s.T_world_body.translation().isApprox(Eigen::Vector3d(1, 2, 1.5)));
    EXPECT_TRUE(s.T_world_body.linear().isIdentity(1e-12));
    EXPECT_TRUE(s.specific_force_body_m_s2.isApprox(Eigen::Vector3d(0, 0, test::kGravity), 1e-12));
    EXPECT_EQ(s.angular_velocity_body_rad_s.norm(), 0.0);
  }
}

TEST(Trajectory, HoldTremorIsSmallAndConsistent) {
  const SimulatedPath hold = from_yaml(R"(
kind: hold
start_time_of_day: "16:01"
duration_s: 30
waypoints:
  - {position: [1, 2, 1.5], look_at: [5, -2, 4]}
)");
  // A tilted static pose: the specific force is gravity seen in the tilted frame, within the tremor.
  const TrajectorySample s = hold.at(3);
  EXPECT_NEAR(s.specific_force_body_m_s2.norm(), test::kGravity, 0.05);
  EXPECT_GT(s.specific_force_body_m_s2.x(), 3.0);  // looking up ~32 deg: gravity has a forward part
  const auto e = extremes(hold, 0, 30, 0.01);
  EXPECT_LT((e.max_position - e.min_position).maxCoeff(), 0.02);
  EXPECT_LT(e.turn_rate_deg_s, 5.0);
  for (double t = 0.5; t < 30; t += 1.37) expect_consistent_derivatives(hold, t);
}

TEST(Trajectory, DroneFollowsAltitudeAndDerivativesAreConsistent) {
  const SimulatedPath drone = from_yaml(R"(
kind: drone
start_time_of_day: "9.5"
waypoints:
  - {position: [0, 0, 6], look_at: [0, 10, 5]}
  - {position: [10, 0, 8], look_at: [10, 10, 5]}
  - {position: [20, 0, 7], look_at: [20, 10, 5]}
)");
  EXPECT_DOUBLE_EQ(drone.start_time_of_day_h(), 9.5);
  const auto e = extremes(drone, 0, drone.path_duration_s());
  EXPECT_GT(e.min_position.z(), 5.95);
  EXPECT_LT(e.max_position.z(), 8.3);
  EXPECT_LT(e.speed_m_s, 3.05);
  EXPECT_LE(e.turn_rate_deg_s, 45.0);
  for (double t = 0.02; t < drone.path_duration_s(); t += 0.0731) expect_consistent_derivatives(drone, t);
}

TEST(Trajectory, SameSeedSameTrajectoryOtherSeedOther) {
  const SimulatedPath a = from_yaml(kWalk), b = from_yaml(kWalk);
  std::string other = kWalk;
  other.replace(other.find("seed: 3"), 7, "seed: 4");
  const SimulatedPath c = from_yaml(other);
  for (double t = 0; t < 20; t += 0.77) {
    EXPECT_EQ(a.pose_at(t).matrix(), b.pose_at(t).matrix());
  }
  EXPECT_GT((a.pose_at(5).translation() - c.pose_at(5).translation()).norm(), 1e-5);
}

TEST(Trajectory, LoopRepeatsSmoothly) {
  const SimulatedPath loop = from_yaml(R"(
kind: walk
start_time_of_day: "22:10"
after_end: loop
jitter: {position_rms_m: 0, attitude_rms_deg: 0}
gait: {vertical_amplitude_m: 0, lateral_amplitude_m: 0}
waypoints:
  - {position: [0, 0], yaw_deg: 0}
  - {position: [4, 0]}
  - {position: [4, 4]}
  - {position: [0, 0], yaw_deg: 360}
)");
  const double T = loop.path_duration_s();
  for (double t : {0.3, 2.0, 7.7}) {
    EXPECT_TRUE(loop.pose_at(t + T).isApprox(loop.pose_at(t), 1e-9));
    EXPECT_TRUE(loop.pose_at(t + 3 * T).isApprox(loop.pose_at(t), 1e-9));
  }
  expect_consistent_derivatives(loop, T + 1e-4);
  expect_consistent_derivatives(loop, 2 * T - 1e-4);
  // An open path cannot loop.
  EXPECT_THROW(from_yaml("kind: walk\nstart_time_of_day: 1\nafter_end: loop\nwaypoints: [{position: [0, 0]}, "
                         "{position: [1, 0]}]"),
               config::ConfigError);
}

TEST(TrajectoryConfig, TimeOfDay) {
  EXPECT_DOUBLE_EQ(parse_time_of_day_h("12:45"), 12.75);
  EXPECT_DOUBLE_EQ(parse_time_of_day_h("22:10"), 22.0 + 10.0 / 60);
  EXPECT_DOUBLE_EQ(parse_time_of_day_h("09:00:30"), 9.0 + 30.0 / 3600);
  EXPECT_DOUBLE_EQ(parse_time_of_day_h("16.5"), 16.5);
  for (const char* bad : {"24:00", "12:60", "-1", "noon", "12:3x", "", "12:30:60"}) {
    EXPECT_THROW(parse_time_of_day_h(bad), std::invalid_argument) << bad;
  }
}

void expect_config_error(const std::string& text, const std::string& key) {
  try {
    SimulatedPath t(TrajectoryConfig::from_yaml(text, "bad.yaml"));
    ADD_FAILURE() << "no error, expected one for " << key;
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(e.source(), "bad.yaml");
    EXPECT_EQ(e.key(), key) << e.what();
  }
}

TEST(TrajectoryConfig, ErrorsNameTheKey) {
  const std::string head = "kind: walk\nstart_time_of_day: \"12:00\"\n";
  const std::string two = "waypoints: [{position: [0, 0]}, {position: [5, 0]}]\n";
  expect_config_error(head + two + "speed: 3\n", "speed");
  expect_config_error(head + "waypoints: [{position: [0, 0], lookat: [1, 1, 1]}, {position: [5, 0]}]\n",
                      "waypoints[0].lookat");
  expect_config_error(head + two + "motion: {max_turn_rate_deg_s: 90}\n", "motion.max_turn_rate_deg_s");
  expect_config_error(head + two + "motion: {speed_m_s: fast}\n", "motion.speed_m_s");
  expect_config_error("kind: run\nstart_time_of_day: 1\n" + two, "kind");
  expect_config_error("kind: walk\nstart_time_of_day: \"25:00\"\n" + two, "start_time_of_day");
  expect_config_error(head + "waypoints: [{position: [0, 0]}]\n", "waypoints");
  expect_config_error(head + "waypoints: [{position: [0, 0]}, {position: [0, 0]}]\n",
                      "waypoints[1].position");
  expect_config_error(head + "waypoints: [{position: [0, 0, 1, 2]}, {position: [5, 0]}]\n",
                      "waypoints[0].position");
  expect_config_error(head + "waypoints: [{position: [0, 0], look_at: [0.1, 0, 9]}, {position: [5, 0]}]\n",
                      "waypoints[0].look_at");
  expect_config_error(head + two + "jitter: {attitude_rms_deg: 2.5}\n", "jitter.attitude_rms_deg");
  expect_config_error("kind: hold\nstart_time_of_day: 1\nwaypoints: [{position: [0, 0, 1], yaw_deg: 0}]\n",
                      "duration_s");
  expect_config_error("kind: hold\nstart_time_of_day: 1\nduration_s: 5\nwaypoints: [{position: [0, 0, 1]}]\n",
                      "waypoints[0].look_at");
  expect_config_error("kind: drone\nstart_time_of_day: 1\n" + two, "waypoints[0].position");
  expect_config_error(
      "kind: drone\nstart_time_of_day: 1\ngait: {}\nwaypoints: [{position: [0, 0, 5]}, "
      "{position: [5, 0, 5]}]\n",
      "gait");
}

}  // namespace
}  // namespace thermolio::sim

namespace thermolio::sim {
namespace {

TEST(Trajectory, MotionOfAnOffsetPointMatchesFiniteDifferences) {
  const SimulatedPath walk = SimulatedPath::load_file(default_trajectory_directory() + "/walk.yaml");
  // The LiDAR origin of the Avia in IMU (body) coordinates.
  const Eigen::Vector3d r(0.04165, 0.02326, -0.0284);
  const double h = 1e-5;
  for (double t = 0.5; t < 40; t += 1.93) {
    const RigidPointMotion m = motion_of_point(walk.at(t), r);
    const RigidPointMotion p = motion_of_point(walk.at(t + h), r), n = motion_of_point(walk.at(t - h), r);
    EXPECT_LT((m.position_world_m - walk.pose_at(t) * r).norm(), 1e-15);
    EXPECT_LT(((p.position_world_m - n.position_world_m) / (2 * h) - m.velocity_world_m_s).norm(), 1e-6);
    const Eigen::Vector3d a_fd = (p.velocity_world_m_s - n.velocity_world_m_s) / (2 * h);
    EXPECT_LT((a_fd - m.acceleration_world_m_s2).norm(), 2e-4);
    const Eigen::Vector3d f_fd =
        walk.pose_at(t).linear().transpose() * (a_fd + Eigen::Vector3d(0, 0, test::kGravity));
    EXPECT_LT((f_fd - m.specific_force_body_m_s2).norm(), 2e-4);
  }
  // At the body origin it is the body's own motion.
  const TrajectorySample s = walk.at(3.3);
  EXPECT_EQ(motion_of_point(s, Eigen::Vector3d::Zero()).specific_force_body_m_s2, s.specific_force_body_m_s2);
}

TEST(PoseTable, InterpolatesWithinMicrometres) {
  const SimulatedPath walk = SimulatedPath::load_file(default_trajectory_directory() + "/walk.yaml");
  const PoseTable table(walk, 0.0, 40.0, 1000.0);
  double worst_m = 0, worst_rad = 0;
  for (double t = 0.00037; t < 40; t += 0.0123) {
    const Eigen::Isometry3d a = table.pose_at(t), b = walk.pose_at(t);
    worst_m = std::max(worst_m, (a.translation() - b.translation()).norm());
    worst_rad = std::max(worst_rad, Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle());
  }
  EXPECT_LT(worst_m, 2e-6);
  EXPECT_LT(worst_rad, 1e-6);
  EXPECT_GT(worst_m, 0.0);  // it does interpolate (not the exact pose)
  EXPECT_TRUE(table.pose_at(-5).isApprox(walk.pose_at(0), 1e-12));
  EXPECT_TRUE(table.pose_at(1e9).isApprox(walk.pose_at(40), 1e-12));
  EXPECT_THROW(PoseTable(walk, 1, 1), std::invalid_argument);
  EXPECT_THROW(PoseTable(walk, 0, 1, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace thermolio::sim
