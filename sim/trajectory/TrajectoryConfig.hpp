#pragma once
// What a trajectory file says (format: sim/trajectories/README.md): the kind of motion, the waypoints,
// the limits the motion keeps, hand jitter and gait, the time of day and the seed. Each key is declared with
// its field (config::key); loading reads them through config::ConfigSchema and adds the rules that depend on
// the kind and on other keys (unknown key, wrong type, out-of-range value -> config::ConfigError naming the
// file and the key).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/config/ConfigSchema.hpp"

namespace thermolio::sim {

enum class TrajectoryKind {
  kWalk,   // handheld, walking along waypoints at eye height, with gait bob and hand jitter
  kHold,   // static in front of a region (the paper's fixed-view mode), optional tremor
  kDrone,  // 3D waypoints with altitude, smooth velocity, gimbal yaw/pitch toward targets
};
const char* to_string(TrajectoryKind kind) noexcept;

enum class AfterEnd {
  kHold,  // past its end the trajectory rests at its last pose (jitter and tremor go on)
  kLoop,  // starts again; needs the last waypoint to repeat the first one's position and heading
};

struct Waypoint {
  // World; walk: z = motion.height_m if given as [x, y].
  Eigen::Vector3d position_m =
      config::key(&position_m, "position", Eigen::Vector3d::Zero(),
                  config::Check<Eigen::Vector3d>(config::Check<double>{-1e6, 1e6}).at_least(2),
                  "[x, y, z] (walk: [x, y] at motion.height_m), m", config::required);
  // Where the rig looks when it passes this waypoint (one of three; default kPath):
  enum class Look { kPath, kTarget, kAngles };
  Look look = Look::kPath;
  // kTarget: a world point.
  Eigen::Vector3d look_at_m = config::key(&look_at_m, "look_at", Eigen::Vector3d::Zero(),
                                          config::Check<double>{-1e6, 1e6}, "Point looked at, m");
  // kAngles: heading, 0 = +x, 90 = +y.
  double yaw_deg = config::key(&yaw_deg, "yaw_deg", 0.0, {-3600.0, 3600.0}, "Heading, deg (0 = +x, 90 = +y)");
  // Pitch for kPath and kAngles; positive looks down (rotation about the body's y = left axis).
  std::optional<double> pitch_deg =
      config::key(&pitch_deg, "pitch_deg", std::nullopt, {-80.0, 80.0}, "Pitch, deg (positive: down)");
  // A stop: the rig comes to rest here and stays dwell_s seconds (0: stop and go on at once).
  std::optional<double> dwell_s = config::key(&dwell_s, "dwell_s", std::nullopt, {0.0, 3600.0}, "Stop here, s");
  // Speed on the way to this waypoint (default motion.speed_m_s).
  std::optional<double> speed_m_s =
      config::key(&speed_m_s, "speed_m_s", std::nullopt, {config::positive, 20.0}, "Speed to here, m/s");
};

struct MotionConfig {
  // Nominal speed between waypoints. Kind defaults: walk 1.0, drone 2.0.
  double speed_m_s = config::key(&speed_m_s, "speed_m_s", 1.0, {config::positive, 20.0}, "Nominal speed, m/s");
  // Limits of the planned path (gait and jitter come on top, see SimulatedPath): the timing is stretched
  // until they hold. Walk defaults 1.4 m/s, 1.0 m/s^2, 60 deg/s (the maximum allowed for walk); drone 3.0,
  // 1.5, 45; hold 0.5, 0.5, 30 (unused by a still pose).
  double max_speed_m_s =
      config::key(&max_speed_m_s, "max_speed_m_s", 1.4, {config::positive, 30.0}, "Speed limit, m/s");
  double max_accel_m_s2 =
      config::key(&max_accel_m_s2, "max_accel_m_s2", 1.0, {config::positive, 20.0}, "Acceleration limit, m/s^2");
  // Bound on the magnitude of the angular velocity, jitter included (walk: at most 60).
  double max_turn_rate_deg_s = config::key(&max_turn_rate_deg_s, "max_turn_rate_deg_s", 60.0,
                                           {config::positive, 360.0}, "Turn rate limit, deg/s");
  // Walk: height of the rig above the ground for waypoints given as [x, y] (eye height).
  double height_m = config::key(&height_m, "height_m", 1.6, {config::positive, 3.0}, "Height of [x, y] waypoints, m");
  // Pitch for waypoints that look along the path and give no pitch_deg.
  double pitch_deg = config::key(&pitch_deg, "pitch_deg", 0.0, {-80.0, 80.0}, "Pitch along the path, deg");
};

struct JitterConfig {
  // RMS per axis of smooth band-limited wander: position (world x, y, z) and attitude (roll, pitch, yaw).
  // Kind defaults: walk 4 mm / 0.5 deg, hold 1.5 mm / 0.15 deg (hand tremor; 0 for a tripod), drone
  // 2 mm / 0.1 deg (gimbal residual).
  double position_rms_m =
      config::key(&position_rms_m, "position_rms_m", 0.004, {0.0, 0.05}, "Position wander RMS per axis, m");
  double attitude_rms_deg =
      config::key(&attitude_rms_deg, "attitude_rms_deg", 0.5, {0.0, 3.0}, "Attitude wander RMS per axis, deg");
  // Band of the wander. Walk and hold 0.2 .. 3 Hz, drone 0.5 .. 8 Hz.
  double min_frequency_hz =
      config::key(&min_frequency_hz, "min_frequency_hz", 0.2, {config::positive, 20.0}, "Lower band edge, Hz");
  double max_frequency_hz =
      config::key(&max_frequency_hz, "max_frequency_hz", 3.0, {config::positive, 20.0}, "Upper band edge, Hz");
  int components_per_axis =
      config::key(&components_per_axis, "components_per_axis", 6, {1, 32}, "Sinusoids per axis");
};

struct GaitConfig {  // walk only
  // Walking cadence (steps per second); the head bobs once per step and sways once per stride (two steps).
  double step_frequency_hz =
      config::key(&step_frequency_hz, "step_frequency_hz", 1.8, {0.5, 3.0}, "Steps per second, Hz");
  // Amplitudes (half the peak-to-peak) at full walking speed: the vertical bob of 2 cm peak to peak, a
  // lateral sway of 2 cm. Both fade out as the walker stops.
  double vertical_amplitude_m =
      config::key(&vertical_amplitude_m, "vertical_amplitude_m", 0.01, {0.0, 0.05}, "Vertical bob, m");
  double lateral_amplitude_m =
      config::key(&lateral_amplitude_m, "lateral_amplitude_m", 0.01, {0.0, 0.05}, "Lateral sway, m");
};

// How a trajectory file gives a time of day (config::custom_key): "HH:MM", "HH:MM:SS" or hours.
std::shared_ptr<const config::KeyKind> time_of_day_key();

struct TrajectoryConfig {
  std::string version = config::key(&version, "version", "1", {"1"}, "Trajectory format version");
  std::string source;  // the file it came from (for messages)
  std::string description = config::key(&description, "description", "", "Free text");
  // The scene it was made for ("overpass", "hall"); informative.
  std::string scene = config::key(&scene, "scene", "", "The scene it was made for");
  TrajectoryKind kind = config::key(&kind, "kind", TrajectoryKind::kWalk,
                                    {{TrajectoryKind::kWalk, "walk"},
                                     {TrajectoryKind::kHold, "hold"},
                                     {TrajectoryKind::kDrone, "drone"}},
                                    "Kind of motion", config::required);
  // Local solar time of day at t = 0, in hours (file: "HH:MM", "HH:MM:SS" or a number of hours).
  double start_time_of_day_h = config::custom_key(&start_time_of_day_h, "start_time_of_day", 12.0,
                                                  time_of_day_key(), "Time of day at t = 0", config::required);
  // Walk and drone: at least this long (the end pose is held if the path is shorter). Hold: required.
  std::optional<double> duration_s =
      config::key(&duration_s, "duration_s", std::nullopt, {config::positive, 1e6}, "Duration, s");
  std::uint64_t seed = config::key(&seed, "seed", std::uint64_t{1}, "Random seed");
  AfterEnd after_end = config::key(&after_end, "after_end", AfterEnd::kHold,
                                   {{AfterEnd::kHold, "hold"}, {AfterEnd::kLoop, "loop"}}, "After the end");
  // Walk and drone: the rig rests at its first waypoint for this long before the path starts (an IMU-based
  // initialisation wants 1-2 s of near-stillness). The whole path, gait and loop included, is delayed by it.
  double start_hold_s =
      config::key(&start_hold_s, "start_hold_s", 0.0, {0.0, 600.0}, "Rest at the first waypoint, s");
  // The jitter during that rest, as a fraction of the jitter (0: perfectly still, as set down on a support;
  // ~0.1-0.3: a person holding the rig still). It ramps smoothly to 1 over the first second of motion.
  double start_hold_jitter_scale = config::key(&start_hold_jitter_scale, "start_hold_jitter_scale", 0.0,
                                               {0.0, 1.0}, "Jitter during the rest, fraction");
  MotionConfig motion = config::group(&motion, "motion");
  JitterConfig jitter = config::group(&jitter, "jitter");
  GaitConfig gait = config::group(&gait, "gait");
  std::vector<Waypoint> waypoints = config::group_list(&waypoints, "waypoints", config::required);

  // The defaults of one kind (see the field comments).
  static TrajectoryConfig defaults_for(TrajectoryKind kind);
  // Throws config::ConfigError(source, key, why).
  static TrajectoryConfig from_yaml(const std::string& text, const std::string& source);
  static TrajectoryConfig load_file(const std::string& path);
};

// "HH:MM", "HH:MM:SS" or a decimal number of hours -> hours in [0, 24). Throws std::invalid_argument.
double parse_time_of_day_h(const std::string& text);

}  // namespace thermolio::sim
