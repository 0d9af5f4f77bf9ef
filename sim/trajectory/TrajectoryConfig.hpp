#pragma once
// What a trajectory file says (format: sim/trajectories/README.md): the kind of motion, the waypoints,
// the limits the motion keeps, hand jitter and gait, the time of day and the seed. Loading validates every
// key (unknown key, wrong type, out-of-range value -> config::ConfigError naming the file and the key).
#include <Eigen/Core>
#include <cstdint>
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
  Eigen::Vector3d position_m =
      Eigen::Vector3d::Zero();  // world; walk: z = motion.height_m if given as [x, y]
  // Where the rig looks when it passes this waypoint (one of three; default kPath):
  enum class Look { kPath, kTarget, kAngles };
  Look look = Look::kPath;
  Eigen::Vector3d look_at_m = Eigen::Vector3d::Zero();  // kTarget: a world point
  double yaw_deg = 0.0;                                 // kAngles: heading, 0 = +x, 90 = +y
  // Pitch for kPath and kAngles; positive looks down (rotation about the body's y = left axis).
  std::optional<double> pitch_deg;
  // A stop: the rig comes to rest here and stays dwell_s seconds (0: stop and go on at once).
  std::optional<double> dwell_s;
  // Speed on the way to this waypoint (default motion.speed_m_s).
  std::optional<double> speed_m_s;
};

struct MotionConfig {
  // Nominal speed between waypoints. Kind defaults: walk 1.0, drone 2.0.
  double speed_m_s = 1.0;
  // Limits of the planned path (gait and jitter come on top, see SimulatedPath): the timing is stretched
  // until they hold. Walk defaults 1.4 m/s, 1.0 m/s^2, 60 deg/s (the maximum allowed for walk); drone 3.0,
  // 1.5, 45; hold 0.5, 0.5, 30 (unused by a still pose).
  double max_speed_m_s = 1.4;
  double max_accel_m_s2 = 1.0;
  // Bound on the magnitude of the angular velocity, jitter included.
  double max_turn_rate_deg_s = 60.0;
  // Walk: height of the rig above the ground for waypoints given as [x, y] (eye height).
  double height_m = 1.6;
  // Pitch for waypoints that look along the path and give no pitch_deg.
  double pitch_deg = 0.0;
};

struct JitterConfig {
  // RMS per axis of smooth band-limited wander: position (world x, y, z) and attitude (roll, pitch, yaw).
  // Kind defaults: walk 4 mm / 0.5 deg, hold 1.5 mm / 0.15 deg (hand tremor; 0 for a tripod), drone
  // 2 mm / 0.1 deg (gimbal residual).
  double position_rms_m = 0.004;
  double attitude_rms_deg = 0.5;
  // Band of the wander. Walk and hold 0.2 .. 3 Hz, drone 0.5 .. 8 Hz.
  double min_frequency_hz = 0.2;
  double max_frequency_hz = 3.0;
  int components_per_axis = 6;
};

struct GaitConfig {  // walk only
  // Walking cadence (steps per second); the head bobs once per step and sways once per stride (two steps).
  double step_frequency_hz = 1.8;
  // Amplitudes (half the peak-to-peak) at full walking speed: the vertical bob of 2 cm peak to peak, a
  // lateral sway of 2 cm. Both fade out as the walker stops.
  double vertical_amplitude_m = 0.01;
  double lateral_amplitude_m = 0.01;
};

struct TrajectoryConfig {
  std::string version = "1";
  std::string source;       // the file it came from (for messages)
  std::string description;  // free text
  std::string scene;        // the scene it was made for ("overpass", "hall"); informative
  TrajectoryKind kind = TrajectoryKind::kWalk;
  // Local solar time of day at t = 0, in hours (file: "HH:MM", "HH:MM:SS" or a number of hours).
  double start_time_of_day_h = 12.0;
  // Walk and drone: at least this long (the end pose is held if the path is shorter). Hold: required.
  std::optional<double> duration_s;
  std::uint64_t seed = 1;
  AfterEnd after_end = AfterEnd::kHold;
  // Walk and drone: the rig rests at its first waypoint for this long before the path starts (an IMU-based
  // initialisation wants 1-2 s of near-stillness). The whole path, gait and loop included, is delayed by it.
  double start_hold_s = 0.0;
  // The jitter during that rest, as a fraction of the jitter (0: perfectly still, as set down on a support;
  // ~0.1-0.3: a person holding the rig still). It ramps smoothly to 1 over the first second of motion.
  double start_hold_jitter_scale = 0.0;
  MotionConfig motion;
  JitterConfig jitter;
  GaitConfig gait;
  std::vector<Waypoint> waypoints;

  // The defaults of one kind (see the field comments).
  static TrajectoryConfig defaults_for(TrajectoryKind kind);
  // Throws config::ConfigError(source, key, why).
  static TrajectoryConfig from_yaml(const std::string& text, const std::string& source);
  static TrajectoryConfig load_file(const std::string& path);
};

// "HH:MM", "HH:MM:SS" or a decimal number of hours -> hours in [0, 24). Throws std::invalid_argument.
double parse_time_of_day_h(const std::string& text);

}  // namespace thermolio::sim
