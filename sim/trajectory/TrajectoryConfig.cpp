#include "sim/trajectory/TrajectoryConfig.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "common/config/ConfigSchema.hpp"

namespace thermolio::sim {

using config::ConfigError;

const char* to_string(TrajectoryKind kind) noexcept {
  switch (kind) {
    case TrajectoryKind::kWalk:
      return "walk";
    case TrajectoryKind::kHold:
      return "hold";
    case TrajectoryKind::kDrone:
      return "drone";
  }
  return "?";
}

double parse_time_of_day_h(const std::string& text) {
  auto number = [&](std::string_view part, double& out) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), out);
    return ec == std::errc() && end == part.data() + part.size();
  };
  double hours = 0;
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos) {
    if (!number(text, hours)) throw std::invalid_argument("'" + text + "' is not HH:MM, HH:MM:SS or hours");
  } else {
    const std::string_view all(text);
    const std::size_t colon2 = text.find(':', colon + 1);
    double h = 0, m = 0, s = 0;
    const bool ok =
        number(all.substr(0, colon), h) &&
        number(all.substr(colon + 1, colon2 == std::string::npos ? std::string::npos : colon2 - colon - 1),
               m) &&
        (colon2 == std::string::npos || number(all.substr(colon2 + 1), s));
    if (!ok || h != std::floor(h) || m != std::floor(m) || m >= 60 || s < 0 || s >= 60) {
      throw std::invalid_argument("'" + text + "' is not HH:MM or HH:MM:SS");
    }
    hours = h + m / 60.0 + s / 3600.0;
  }
  if (!(hours >= 0 && hours < 24)) throw std::invalid_argument("'" + text + "' is outside 00:00 .. 24:00");
  return hours;
}

TrajectoryConfig TrajectoryConfig::defaults_for(TrajectoryKind kind) {
  TrajectoryConfig c;
  c.kind = kind;
  switch (kind) {
    case TrajectoryKind::kWalk:
      break;  // the struct defaults are the walk's
    case TrajectoryKind::kHold:
      c.motion = {0.5, 0.5, 0.5, 30.0, 1.6, 0.0};
      c.jitter.position_rms_m = 0.0015;
      c.jitter.attitude_rms_deg = 0.15;
      break;
    case TrajectoryKind::kDrone:
      c.motion = {2.0, 3.0, 1.5, 45.0, 1.6, 0.0};
      c.jitter = {0.002, 0.1, 0.5, 8.0, 6};
      break;
  }
  return c;
}

namespace {

class TimeOfDayKind final : public config::KeyKind {
 public:
  std::string type() const override { return "time of day"; }
  std::string allowed() const override { return "HH:MM, HH:MM:SS or hours, 00:00 .. 24:00"; }
  bool is_list() const override { return false; }
  std::string item_type() const override { return ""; }
  std::string format(const void* field) const override {
    return config::format_value(*static_cast<const double*>(field));
  }
  std::string assign_scalar(void* field, const std::string& text) const override {
    try {
      *static_cast<double*>(field) = parse_time_of_day_h(text);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  }
  std::string assign_list(void*, const std::vector<std::string>&, std::size_t*) const override {
    return "expected a time of day, got a list";
  }
  std::string refusal(const void* field) const override {
    const double h = *static_cast<const double*>(field);
    return h >= 0 && h < 24 ? "" : "value " + config::format_value(h) + " is outside 00:00 .. 24:00";
  }
};

}  // namespace

std::shared_ptr<const config::KeyKind> time_of_day_key() { return std::make_shared<TimeOfDayKind>(); }

TrajectoryConfig TrajectoryConfig::from_yaml(const std::string& text, const std::string& source) {
  // The kind chooses the defaults: read once to learn it, then into that kind's defaults.
  TrajectoryConfig c;
  {
    config::ConfigSchema first;
    first.add_group("", &c).load_yaml(text, source);
  }
  const TrajectoryKind kind = c.kind;
  c = defaults_for(kind);
  config::ConfigSchema schema;
  schema.add_group("", &c).load_yaml(text, source);
  c.source = source;
  const auto given = [&](const std::string& key) { return schema.given().count(key) != 0; };
  const auto fail = [&](const std::string& key, const std::string& why) {
    throw ConfigError(source, key, why);
  };
  const bool hold = kind == TrajectoryKind::kHold;

  if (hold && !c.duration_s) fail("duration_s", "missing (required for kind hold)");
  if (hold && c.after_end == AfterEnd::kLoop) fail("after_end", "a hold cannot loop");
  if (hold) {
    if (given("start_hold_s")) fail("start_hold_s", "not used by a hold (it is still throughout)");
    if (given("start_hold_jitter_scale")) fail("start_hold_jitter_scale", "not used by a hold");
  } else if (given("start_hold_jitter_scale") && c.start_hold_s == 0.0) {
    fail("start_hold_jitter_scale", "needs start_hold_s > 0");
  }
  if (c.motion.max_speed_m_s < c.motion.speed_m_s) fail("motion.max_speed_m_s", "must be >= speed_m_s");
  if (kind == TrajectoryKind::kWalk && c.motion.max_turn_rate_deg_s > 60.0) {
    fail("motion.max_turn_rate_deg_s", "value " + config::format_value(c.motion.max_turn_rate_deg_s) +
                                           " is out of range; allowed > 0.0 and <= 60.0 for kind walk");
  }
  if (c.jitter.max_frequency_hz < c.jitter.min_frequency_hz)
    fail("jitter.max_frequency_hz", "must be >= min_frequency_hz");
  if (given("gait") && kind != TrajectoryKind::kWalk) fail("gait", "only for kind walk");

  if (c.waypoints.empty()) fail("waypoints", "needs at least one waypoint");
  if (hold && c.waypoints.size() != 1) fail("waypoints", "a hold has exactly one waypoint");
  if (!hold && c.waypoints.size() < 2) fail("waypoints", "needs at least two waypoints");
  for (std::size_t i = 0; i < c.waypoints.size(); ++i) {
    Waypoint& w = c.waypoints[i];
    const std::string at = "waypoints[" + std::to_string(i) + "].";
    if (schema.given().find(at + "position")->second == 2) {
      if (kind != TrajectoryKind::kWalk) fail(at + "position", "expected a list of 3 numbers, got 2");
      w.position_m.z() = c.motion.height_m;
    }
    if (w.position_m.z() < 0.0) fail(at + "position", "below the ground (z < 0)");
    const bool has_target = given(at + "look_at"), has_yaw = given(at + "yaw_deg");
    if (has_target && has_yaw) fail(at + "yaw_deg", "give either look_at or yaw_deg, not both");
    if (has_target) {
      w.look = Waypoint::Look::kTarget;
      if (w.pitch_deg) fail(at + "pitch_deg", "look_at sets the pitch; drop pitch_deg");
      const Eigen::Vector3d d = w.look_at_m - w.position_m;
      if (d.head<2>().norm() < 0.5) fail(at + "look_at", "target less than 0.5 m away horizontally");
      const double pitch = std::atan2(d.z(), d.head<2>().norm()) * 180.0 / std::numbers::pi;
      if (std::abs(pitch) > 80.0) fail(at + "look_at", "target more than 80 deg above or below the horizon");
    } else if (has_yaw) {
      w.look = Waypoint::Look::kAngles;
    }
    if (w.speed_m_s && *w.speed_m_s > c.motion.max_speed_m_s)
      fail(at + "speed_m_s", "above motion.max_speed_m_s");
    if (hold) {
      if (w.look == Waypoint::Look::kPath) fail(at + "look_at", "a hold needs look_at or yaw_deg");
      if (w.dwell_s || w.speed_m_s) fail(at + (w.dwell_s ? "dwell_s" : "speed_m_s"), "not used by a hold");
    }
  }
  return c;
}

TrajectoryConfig TrajectoryConfig::load_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot open the trajectory file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return from_yaml(text.str(), path);
}

}  // namespace thermolio::sim
