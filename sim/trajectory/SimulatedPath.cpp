#include "sim/trajectory/SimulatedPath.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>

#include "sim/sensors/ImuNoiseModel.hpp"

namespace thermolio::sim {

using config::ConfigError;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// The gait fades in with the planned horizontal speed v as v^2 / (v^2 + c^2): half its amplitude at
// v = c, 92 % at a walking 1 m/s, nothing at rest.
constexpr double kGaitFadeSpeed_m_s = 0.3;
// Samples per spline piece when checking the limits.
constexpr int kLimitSamplesPerPiece = 64;
constexpr int kMaxPlanningIterations = 400;
// After the start hold the jitter grows from start_hold_jitter_scale to full over this long.
constexpr double kJitterRampS = 1.0;

double wrap_pi(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

std::string text_of(double v) {
  std::ostringstream out;
  out.precision(4);
  out << v;
  return out.str();
}

}  // namespace

struct SimulatedPath::Knot {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  bool stop = false;       // zero velocity and acceleration here
  bool departure = false;  // the second knot of a dwell
  const Waypoint* waypoint = nullptr;
  std::size_t waypoint_index = 0;
};

SimulatedPath::SimulatedPath(const TrajectoryConfig& config) : config_(config) {
  std::mt19937_64 engine(config_.seed);
  const JitterConfig& j = config_.jitter;
  for (int axis = 0; axis < 6; ++axis) {
    const double rms = axis < 3 ? j.position_rms_m : j.attitude_rms_deg * kDeg;
    jitter_[axis] =
        BandLimitedNoise({rms, j.min_frequency_hz, j.max_frequency_hz, j.components_per_axis}, engine);
  }
  gait_phase_vertical_rad_ = 2.0 * std::numbers::pi * uniform01(engine);
  gait_phase_lateral_rad_ = 2.0 * std::numbers::pi * uniform01(engine);

  jitter_turn_rate_bound_rad_s_ = jitter_[3].max_rate() + jitter_[4].max_rate() + jitter_[5].max_rate();
  double accel = std::hypot(jitter_[0].max_second_derivative(), jitter_[1].max_second_derivative(),
                            jitter_[2].max_second_derivative());
  if (config_.kind == TrajectoryKind::kWalk) {
    // Bob A w^2 and sway A (w/2)^2, plus the fade's own derivatives (bounded here by the same again: the
    // fade changes over seconds, the gait within half a second).
    const double w = 2.0 * std::numbers::pi * config_.gait.step_frequency_hz;
    accel +=
        2.0 * (config_.gait.vertical_amplitude_m * w * w + config_.gait.lateral_amplitude_m * w * w / 4.0);
  }
  disturbance_accel_bound_m_s2_ = accel;
  plan();
}

SimulatedPath SimulatedPath::load_file(const std::string& path) {
  return SimulatedPath(TrajectoryConfig::load_file(path));
}

std::string default_trajectory_directory() {
  if (const char* env = std::getenv("THERMOLIO_TRAJECTORY_DIR"); env != nullptr && *env != '\0') return env;
  return THERMOLIO_TRAJECTORY_SOURCE_DIR;
}

RigidPointMotion motion_of_point(const TrajectorySample& s, const Eigen::Vector3d& r_body_m) {
  const Eigen::Matrix3d& R = s.T_world_body.linear();
  const Eigen::Vector3d& w = s.angular_velocity_body_rad_s;
  const Eigen::Vector3d& alpha = s.angular_acceleration_body_rad_s2;
  RigidPointMotion m;
  m.position_world_m = s.T_world_body * r_body_m;
  m.velocity_world_m_s = s.velocity_world_m_s + R * w.cross(r_body_m);
  m.acceleration_world_m_s2 =
      s.acceleration_world_m_s2 + R * (alpha.cross(r_body_m) + w.cross(w.cross(r_body_m)));
  m.specific_force_body_m_s2 =
      R.transpose() * (m.acceleration_world_m_s2 - Eigen::Vector3d(0.0, 0.0, -kStandardGravity_m_s2));
  return m;
}

std::string SimulatedPath::file_for_name(const std::string& name, const std::string& directory) {
  if (name.find('/') != std::string::npos || (name.size() > 5 && name.ends_with(".yaml"))) return name;
  return directory + "/" + name + ".yaml";
}

void SimulatedPath::plan() {
  const MotionConfig& motion = config_.motion;
  const std::vector<Waypoint>& wps = config_.waypoints;
  if (wps.empty()) throw ConfigError(config_.source, "waypoints", "needs at least one waypoint");

  std::vector<Knot> knots;
  for (std::size_t i = 0; i < wps.size(); ++i) {
    const bool end = i == 0 || i + 1 == wps.size();
    knots.push_back({wps[i].position_m, end || wps[i].dwell_s.has_value(), false, &wps[i], i});
    if (wps[i].dwell_s && *wps[i].dwell_s > 0) knots.push_back({wps[i].position_m, true, true, &wps[i], i});
  }
  std::vector<double> durations;
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    const double distance = (knots[k + 1].p - knots[k].p).norm();
    if (knots[k + 1].departure) {
      durations.push_back(*knots[k + 1].waypoint->dwell_s);
    } else if (distance < 1e-6) {
      throw ConfigError(config_.source,
                        "waypoints[" + std::to_string(knots[k + 1].waypoint_index) + "].position",
                        "repeats the previous waypoint's position; use dwell_s to stay somewhere");
    } else {
      durations.push_back(distance / knots[k + 1].waypoint->speed_m_s.value_or(motion.speed_m_s));
    }
  }

  const double turn_limit = motion.max_turn_rate_deg_s * kDeg;
  const double turn_budget = 0.98 * turn_limit - jitter_turn_rate_bound_rad_s_;
  if (turn_budget < 0.3 * turn_limit) {
    throw ConfigError(
        config_.source, "jitter.attitude_rms_deg",
        "the attitude jitter alone turns up to " + text_of(jitter_turn_rate_bound_rad_s_ / kDeg) +
            " deg/s, too much of motion.max_turn_rate_deg_s = " + text_of(motion.max_turn_rate_deg_s));
  }

  bool within_limits = knots.size() == 1;
  for (int iteration = 0; iteration < kMaxPlanningIterations; ++iteration) {
    build_splines(knots, durations);
    if (knots.size() == 1) break;
    within_limits = true;
    for (std::size_t piece = 0; piece < durations.size(); ++piece) {
      const double t0 = knot_times_s_[piece];
      double speed = 0, accel = 0, turn = 0;
      for (int s = 0; s <= kLimitSamplesPerPiece; ++s) {
        const double t = t0 + durations[piece] * s / kLimitSamplesPerPiece;
        const Jet x = x_.at(t).jet, y = y_.at(t).jet, z = z_.at(t).jet;
        speed = std::max(speed, std::sqrt(x.d1 * x.d1 + y.d1 * y.d1 + z.d1 * z.d1));
        accel = std::max(accel, std::sqrt(x.d2 * x.d2 + y.d2 * y.d2 + z.d2 * z.d2));
        turn = std::max(turn, std::hypot(yaw_.at(t).jet.d1, pitch_.at(t).jet.d1));
      }
      const double factor = std::max(
          {speed / motion.max_speed_m_s, std::sqrt(accel / motion.max_accel_m_s2), turn / turn_budget});
      if (factor > 1.0) {
        durations[piece] *= std::min(factor, 1.5) * 1.01;
        within_limits = false;
      }
    }
    if (within_limits) break;
  }
  if (!within_limits) {
    throw ConfigError(config_.source, "waypoints",
                      "no timing found that keeps the motion limits (speed, acceleration, turn rate)");
  }
  plan_end_s_ = knot_times_s_.back();
  path_end_s_ = config_.start_hold_s + plan_end_s_;
  duration_s_ = std::max(path_end_s_, config_.duration_s.value_or(0.0));

  if (config_.after_end == AfterEnd::kLoop) {
    const SplineKnot& y0 = yaw_.knots().front();
    const SplineKnot& y1 = yaw_.knots().back();
    const bool closed = (knots.front().p - knots.back().p).norm() < 1e-9 &&
                        std::abs(wrap_pi(y1.value - y0.value)) < 0.1 * kDeg &&
                        std::abs(pitch_.knots().back().value - pitch_.knots().front().value) < 0.1 * kDeg;
    if (!closed) {
      throw ConfigError(config_.source, "after_end",
                        "loop needs the last waypoint to repeat the first one's position and heading");
    }
    loop_yaw_advance_rad_ = y1.value - y0.value;
  }
  for (double& k : knot_times_s_) k += config_.start_hold_s;
}

void SimulatedPath::build_splines(const std::vector<Knot>& knots, const std::vector<double>& durations) {
  const std::size_t n = knots.size();
  knot_times_s_.assign(n, 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k) knot_times_s_[k + 1] = knot_times_s_[k] + durations[k];

  // Position, per axis: velocity at a moving knot = the chord over both neighbouring pieces (Catmull-Rom),
  // limited as Fritsch-Carlson do (zero where the coordinate turns back, at most three times the smaller
  // neighbouring slope) so the path does not overshoot a waypoint's height or side; acceleration = the change
  // of the neighbouring knots' velocities over the same span (zero where the velocity was zeroed). Zero at
  // stops.
  std::vector<Eigen::Vector3d> vel(n, Eigen::Vector3d::Zero()), acc(n, Eigen::Vector3d::Zero());
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (knots[k].stop) continue;
    const double h0 = durations[k - 1], h1 = durations[k];
    for (int axis = 0; axis < 3; ++axis) {
      const double s0 = (knots[k].p[axis] - knots[k - 1].p[axis]) / h0;
      const double s1 = (knots[k + 1].p[axis] - knots[k].p[axis]) / h1;
      if (s0 * s1 <= 0.0) continue;
      const double v = (knots[k + 1].p[axis] - knots[k - 1].p[axis]) / (h0 + h1);
      vel[k][axis] = std::copysign(std::min(std::abs(v), 3.0 * std::min(std::abs(s0), std::abs(s1))), v);
    }
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (knots[k].stop) continue;
    for (int axis = 0; axis < 3; ++axis) {
      if (vel[k][axis] == 0.0) continue;
      acc[k][axis] = (vel[k + 1][axis] - vel[k - 1][axis]) / (durations[k - 1] + durations[k]);
    }
  }
  std::vector<Eigen::Vector3d> chord(n > 1 ? n - 1 : 0);
  for (std::size_t k = 0; k + 1 < n; ++k) chord[k] = (knots[k + 1].p - knots[k].p) / durations[k];

  // Heading at each knot.
  std::vector<double> yaw(n), pitch(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Waypoint& w = *knots[k].waypoint;
    const double path_pitch = w.pitch_deg.value_or(config_.motion.pitch_deg) * kDeg;
    switch (w.look) {
      case Waypoint::Look::kTarget: {
        const Eigen::Vector3d d = w.look_at_m - knots[k].p;
        yaw[k] = std::atan2(d.y(), d.x());
        pitch[k] = -std::atan2(d.z(), d.head<2>().norm());
        break;
      }
      case Waypoint::Look::kAngles:
        yaw[k] = w.yaw_deg * kDeg;
        pitch[k] = path_pitch;
        break;
      case Waypoint::Look::kPath: {
        Eigen::Vector3d dir = vel[k];
        // At a stop: the way out (at the start or when leaving a dwell), else the way in.
        auto forward = [&]() {
          for (std::size_t j = k; j + 1 < n; ++j) {
            if (chord[j].head<2>().norm() > 1e-9) return chord[j];
          }
          return Eigen::Vector3d(Eigen::Vector3d::Zero());
        };
        auto backward = [&]() {
          for (std::size_t j = k; j > 0; --j) {
            if (chord[j - 1].head<2>().norm() > 1e-9) return chord[j - 1];
          }
          return Eigen::Vector3d(Eigen::Vector3d::Zero());
        };
        if (dir.head<2>().norm() < 1e-9) {
          // At a stop: the way out at the start and when leaving a dwell, the way in at the end and when
          // arriving for a dwell; halfway between the two at a stop-and-go (the way in if it reverses).
          const Eigen::Vector3d in = backward(), out = forward();
          const bool arriving_for_dwell = k + 1 < n && knots[k + 1].departure;
          if (k == 0 || knots[k].departure) {
            dir = out.norm() > 0 ? out : in;
          } else if (k + 1 == n || arriving_for_dwell) {
            dir = in.norm() > 0 ? in : out;
          } else {
            dir = in.normalized() + out.normalized();
            if (dir.head<2>().norm() < 1e-3) dir = in;
          }
        }
        yaw[k] = std::atan2(dir.y(), dir.x());
        pitch[k] = path_pitch;
        break;
      }
    }
    if (k > 0) yaw[k] = yaw[k - 1] + wrap_pi(yaw[k] - yaw[k - 1]);
  }

  // Angles: monotone tangents (Fritsch-Carlson: zero where the angle turns back, else the weighted
  // harmonic mean of the neighbouring slopes) and zero second derivative at the knots, so the heading never
  // swings past the headings it is given.
  auto angle_knots = [&](const std::vector<double>& angle) {
    std::vector<SplineKnot> out(n);
    for (std::size_t k = 0; k < n; ++k) {
      out[k].t_s = knot_times_s_[k];
      out[k].value = angle[k];
      if (k == 0 || k + 1 == n) continue;  // at rest at both ends
      const double h0 = durations[k - 1], h1 = durations[k];
      const double s0 = (angle[k] - angle[k - 1]) / h0, s1 = (angle[k + 1] - angle[k]) / h1;
      if (s0 * s1 <= 0.0) continue;
      const double w0 = 2.0 * h1 + h0, w1 = h1 + 2.0 * h0;
      out[k].d1 = (w0 + w1) / (w0 / s0 + w1 / s1);
    }
    return out;
  };
  auto axis_knots = [&](int axis) {
    std::vector<SplineKnot> out(n);
    for (std::size_t k = 0; k < n; ++k)
      out[k] = {knot_times_s_[k], knots[k].p[axis], vel[k][axis], acc[k][axis]};
    return out;
  };
  x_ = QuinticSpline(axis_knots(0));
  y_ = QuinticSpline(axis_knots(1));
  z_ = QuinticSpline(axis_knots(2));
  yaw_ = QuinticSpline(angle_knots(yaw));
  pitch_ = QuinticSpline(angle_knots(pitch));
}

Jet SimulatedPath::jitter_scale_at(double t_s) const {
  const double hold = config_.start_hold_s, s0 = config_.start_hold_jitter_scale;
  if (hold <= 0.0 || t_s >= hold + kJitterRampS) return Jet::constant(1.0);
  if (t_s <= hold) return Jet::constant(s0);
  // Smootherstep S(u) = 10u^3 - 15u^4 + 6u^5: S' and S'' vanish at both ends.
  const double u = (t_s - hold) / kJitterRampS, r = 1.0 / kJitterRampS, k = 1.0 - s0;
  const double S = u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
  const double S1 = 30.0 * u * u * (1.0 - u) * (1.0 - u);
  const double S2 = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u);
  const double S3 = 60.0 * (1.0 - 6.0 * u + 6.0 * u * u);
  return {s0 + k * S, k * S1 * r, k * S2 * r * r, k * S3 * r * r * r};
}

SimulatedPath::Jets SimulatedPath::jets_at(double t_s) const {
  const bool holding = t_s < config_.start_hold_s || t_s < 0.0;
  double tau = std::max(t_s - config_.start_hold_s, 0.0);
  double yaw_offset = 0.0;
  if (tau > plan_end_s_) {
    if (config_.after_end == AfterEnd::kLoop && plan_end_s_ > 0) {
      const double laps = std::floor(tau / plan_end_s_);
      tau -= laps * plan_end_s_;
      yaw_offset = laps * loop_yaw_advance_rad_;
    } else {
      tau = plan_end_s_;
    }
  }
  SplineValue X = x_.at(tau), Y = y_.at(tau), Z = z_.at(tau);
  Jet pitch = pitch_.at(tau).jet, yaw = yaw_.at(tau).jet;
  if (holding) {
    // At rest before the path starts: the start pose with every derivative zero (the spline's own jerk at
    // its first knot is not zero).
    for (SplineValue* v : {&X, &Y, &Z}) *v = SplineValue{Jet::constant(v->jet.v), 0.0};
    pitch = Jet::constant(pitch.v);
    yaw = Jet::constant(yaw.v);
  }
  Jets j{X.jet, Y.jet, Z.jet, Jet{}, pitch, yaw};
  j.yaw.v += yaw_offset;

  if (config_.kind == TrajectoryKind::kWalk) {
    const GaitConfig& g = config_.gait;
    const Jet vx{X.jet.d1, X.jet.d2, X.jet.d3, X.d4};
    const Jet vy{Y.jet.d1, Y.jet.d2, Y.jet.d3, Y.d4};
    const Jet speed2 = vx * vx + vy * vy;
    const Jet fade = speed2 / (speed2 + Jet::constant(kGaitFadeSpeed_m_s * kGaitFadeSpeed_m_s));
    const double w = 2.0 * std::numbers::pi * g.step_frequency_hz;
    const Jet step_phase{w * t_s + gait_phase_vertical_rad_, w, 0.0, 0.0};
    const Jet stride_phase{0.5 * w * t_s + gait_phase_lateral_rad_, 0.5 * w, 0.0, 0.0};
    j.z = j.z + g.vertical_amplitude_m * (fade * sin(step_phase));
    // Sideways to the planned heading.
    const Jet sway = g.lateral_amplitude_m * (fade * sin(stride_phase));
    j.x = j.x - sway * sin(j.yaw);
    j.y = j.y + sway * cos(j.yaw);
  }
  const Jet scale = jitter_scale_at(t_s);
  const bool full = scale.v == 1.0 && scale.d1 == 0.0;
  const auto jitter = [&](int axis) { return full ? jitter_[axis].at(t_s) : scale * jitter_[axis].at(t_s); };
  j.x = j.x + jitter(0);
  j.y = j.y + jitter(1);
  j.z = j.z + jitter(2);
  j.roll = j.roll + jitter(3);
  j.pitch = j.pitch + jitter(4);
  j.yaw = j.yaw + jitter(5);
  return j;
}

namespace {

Eigen::Matrix3d rotation_zyx(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

Eigen::Isometry3d SimulatedPath::pose_at(double t_s) const {
  const Jets j = jets_at(t_s);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = rotation_zyx(j.yaw.v, j.pitch.v, j.roll.v);
  T.translation() = Eigen::Vector3d(j.x.v, j.y.v, j.z.v);
  return T;
}

TrajectorySample SimulatedPath::at(double t_s) const {
  const Jets j = jets_at(t_s);
  TrajectorySample out;
  out.t_s = t_s;
  out.T_world_body.linear() = rotation_zyx(j.yaw.v, j.pitch.v, j.roll.v);
  out.T_world_body.translation() = Eigen::Vector3d(j.x.v, j.y.v, j.z.v);
  out.velocity_world_m_s = Eigen::Vector3d(j.x.d1, j.y.d1, j.z.d1);
  out.acceleration_world_m_s2 = Eigen::Vector3d(j.x.d2, j.y.d2, j.z.d2);
  // Body angular velocity of R = Rz(yaw) Ry(pitch) Rx(roll) from the Euler rates, kept as jets so that its
  // derivative (the angular acceleration) is exact too.
  const Jet& roll = j.roll;
  const Jet& pitch = j.pitch;
  const Jet roll_rate = derivative(j.roll), pitch_rate = derivative(j.pitch), yaw_rate = derivative(j.yaw);
  const Jet wx = roll_rate - yaw_rate * sin(pitch);
  const Jet wy = pitch_rate * cos(roll) + yaw_rate * sin(roll) * cos(pitch);
  const Jet wz = yaw_rate * cos(roll) * cos(pitch) - pitch_rate * sin(roll);
  out.angular_velocity_body_rad_s = Eigen::Vector3d(wx.v, wy.v, wz.v);
  out.angular_acceleration_body_rad_s2 = Eigen::Vector3d(wx.d1, wy.d1, wz.d1);
  const Eigen::Vector3d gravity_world(0.0, 0.0, -kStandardGravity_m_s2);
  out.specific_force_body_m_s2 =
      out.T_world_body.linear().transpose() * (out.acceleration_world_m_s2 - gravity_world);
  return out;
}

double SimulatedPath::time_of_day_h(double t_s) const {
  const double h = std::fmod(config_.start_time_of_day_h + t_s / 3600.0, 24.0);
  return h < 0 ? h + 24.0 : h;
}

}  // namespace thermolio::sim
