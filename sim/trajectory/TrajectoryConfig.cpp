#include "sim/trajectory/TrajectoryConfig.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "common/rig/StrictYaml.hpp"

namespace thermolio::sim {

using config::ConfigError;
using rig::StrictMap;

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

std::string text_of(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

double in_range(const StrictMap& m, const std::string& key, double fallback, double lo, double hi,
                bool lo_open = false) {
  const double v = m.number_or(key, fallback);
  if ((lo_open ? !(v > lo) : !(v >= lo)) || !(v <= hi)) {
    m.fail(key, "value " + text_of(v) + " is out of range; allowed " + (lo_open ? "> " : "") + text_of(lo) +
                    " .. " + text_of(hi));
  }
  return v;
}

Eigen::Vector3d vec3(const std::vector<double>& v, double z_if_2d) {
  return {v[0], v[1], v.size() == 3 ? v[2] : z_if_2d};
}

}  // namespace

TrajectoryConfig TrajectoryConfig::from_yaml(const std::string& text, const std::string& source) {
  const StrictMap root(rig::parse_yaml_text(text, source), source);
  const std::string version = root.string_or("version", "1");
  if (version != "1") root.fail("version", "unsupported version '" + version + "'; this build reads \"1\"");
  const std::string kind_text = root.string("kind");
  TrajectoryKind kind;
  if (kind_text == "walk") {
    kind = TrajectoryKind::kWalk;
  } else if (kind_text == "hold") {
    kind = TrajectoryKind::kHold;
  } else if (kind_text == "drone") {
    kind = TrajectoryKind::kDrone;
  } else {
    root.fail("kind", "'" + kind_text + "' is not one of: walk, hold, drone");
  }
  TrajectoryConfig c = defaults_for(kind);
  c.version = version;
  c.source = source;
  c.description = root.string_or("description", "");
  c.scene = root.string_or("scene", "");

  const std::string tod = root.string("start_time_of_day");
  try {
    c.start_time_of_day_h = parse_time_of_day_h(tod);
  } catch (const std::invalid_argument& e) {
    root.fail("start_time_of_day", e.what());
  }
  if (root.has("duration_s")) c.duration_s = in_range(root, "duration_s", 0, 0, 1e6, true);
  root.raw("duration_s");
  if (kind == TrajectoryKind::kHold && !c.duration_s)
    root.fail("duration_s", "missing (required for kind hold)");
  if (root.has("seed")) {
    const int64_t seed = root.integer("seed");
    if (seed < 0) root.fail("seed", "must be >= 0");
    c.seed = static_cast<std::uint64_t>(seed);
  }
  root.raw("seed");
  const std::string after = root.string_or("after_end", "hold");
  if (after == "hold") {
    c.after_end = AfterEnd::kHold;
  } else if (after == "loop") {
    c.after_end = AfterEnd::kLoop;
  } else {
    root.fail("after_end", "'" + after + "' is not one of: hold, loop");
  }
  if (kind == TrajectoryKind::kHold && c.after_end == AfterEnd::kLoop)
    root.fail("after_end", "a hold cannot loop");
  root.raw("start_hold_s");
  root.raw("start_hold_jitter_scale");
  if (kind == TrajectoryKind::kHold) {
    if (root.has("start_hold_s")) root.fail("start_hold_s", "not used by a hold (it is still throughout)");
    if (root.has("start_hold_jitter_scale")) root.fail("start_hold_jitter_scale", "not used by a hold");
  } else {
    c.start_hold_s = in_range(root, "start_hold_s", 0.0, 0, 600);
    c.start_hold_jitter_scale = in_range(root, "start_hold_jitter_scale", 0.0, 0, 1);
    if (root.has("start_hold_jitter_scale") && c.start_hold_s == 0.0)
      root.fail("start_hold_jitter_scale", "needs start_hold_s > 0");
  }

  root.raw("motion");
  if (root.has("motion")) {
    const StrictMap m = root.map("motion");
    MotionConfig& mc = c.motion;
    mc.speed_m_s = in_range(m, "speed_m_s", mc.speed_m_s, 0, 20, true);
    mc.max_speed_m_s = in_range(m, "max_speed_m_s", mc.max_speed_m_s, 0, 30, true);
    if (mc.max_speed_m_s < mc.speed_m_s) m.fail("max_speed_m_s", "must be >= speed_m_s");
    mc.max_accel_m_s2 = in_range(m, "max_accel_m_s2", mc.max_accel_m_s2, 0, 20, true);
    mc.max_turn_rate_deg_s = in_range(m, "max_turn_rate_deg_s", mc.max_turn_rate_deg_s, 0,
                                      kind == TrajectoryKind::kWalk ? 60.0 : 360.0, true);
    mc.height_m = in_range(m, "height_m", mc.height_m, 0, 3, true);
    mc.pitch_deg = in_range(m, "pitch_deg", mc.pitch_deg, -80, 80);
  }
  root.raw("jitter");
  if (root.has("jitter")) {
    const StrictMap j = root.map("jitter");
    JitterConfig& jc = c.jitter;
    jc.position_rms_m = in_range(j, "position_rms_m", jc.position_rms_m, 0, 0.05);
    jc.attitude_rms_deg = in_range(j, "attitude_rms_deg", jc.attitude_rms_deg, 0, 3);
    jc.min_frequency_hz = in_range(j, "min_frequency_hz", jc.min_frequency_hz, 0, 20, true);
    jc.max_frequency_hz = in_range(j, "max_frequency_hz", jc.max_frequency_hz, 0, 20, true);
    if (jc.max_frequency_hz < jc.min_frequency_hz) j.fail("max_frequency_hz", "must be >= min_frequency_hz");
    jc.components_per_axis =
        static_cast<int>(in_range(j, "components_per_axis", jc.components_per_axis, 1, 32));
    if (j.has("components_per_axis")) j.integer("components_per_axis");  // must be an integer, not 2.5
  }
  root.raw("gait");
  if (root.has("gait")) {
    if (kind != TrajectoryKind::kWalk) root.fail("gait", "only for kind walk");
    const StrictMap g = root.map("gait");
    GaitConfig& gc = c.gait;
    gc.step_frequency_hz = in_range(g, "step_frequency_hz", gc.step_frequency_hz, 0.5, 3.0);
    gc.vertical_amplitude_m = in_range(g, "vertical_amplitude_m", gc.vertical_amplitude_m, 0, 0.05);
    gc.lateral_amplitude_m = in_range(g, "lateral_amplitude_m", gc.lateral_amplitude_m, 0, 0.05);
  }

  const std::vector<StrictMap> points = root.map_list("waypoints");
  if (points.empty()) root.fail("waypoints", "needs at least one waypoint");
  if (kind == TrajectoryKind::kHold && points.size() != 1)
    root.fail("waypoints", "a hold has exactly one waypoint");
  if (kind != TrajectoryKind::kHold && points.size() < 2)
    root.fail("waypoints", "needs at least two waypoints");
  for (const StrictMap& p : points) {
    Waypoint w;
    const std::vector<double> pos =
        kind == TrajectoryKind::kWalk ? p.numbers_any_of("position", {2, 3}) : p.numbers("position", 3);
    w.position_m = vec3(pos, c.motion.height_m);
    if (w.position_m.z() < 0.0) p.fail("position", "below the ground (z < 0)");
    const bool has_target = p.has("look_at"), has_yaw = p.has("yaw_deg");
    p.raw("look_at");
    p.raw("yaw_deg");
    if (has_target && has_yaw) p.fail("yaw_deg", "give either look_at or yaw_deg, not both");
    if (has_target) {
      w.look = Waypoint::Look::kTarget;
      w.look_at_m = vec3(p.numbers("look_at", 3), 0.0);
      if (p.has("pitch_deg")) p.fail("pitch_deg", "look_at sets the pitch; drop pitch_deg");
      const Eigen::Vector3d d = w.look_at_m - w.position_m;
      if (d.head<2>().norm() < 0.5) p.fail("look_at", "target less than 0.5 m away horizontally");
      const double pitch = std::atan2(d.z(), d.head<2>().norm()) * 180.0 / std::numbers::pi;
      if (std::abs(pitch) > 80.0) p.fail("look_at", "target more than 80 deg above or below the horizon");
    } else if (has_yaw) {
      w.look = Waypoint::Look::kAngles;
      w.yaw_deg = in_range(p, "yaw_deg", 0, -3600, 3600);
    }
    p.raw("pitch_deg");
    if (p.has("pitch_deg")) w.pitch_deg = in_range(p, "pitch_deg", 0, -80, 80);
    p.raw("dwell_s");
    if (p.has("dwell_s")) w.dwell_s = in_range(p, "dwell_s", 0, 0, 3600);
    p.raw("speed_m_s");
    if (p.has("speed_m_s")) {
      w.speed_m_s = in_range(p, "speed_m_s", 0, 0, 20, true);
      if (*w.speed_m_s > c.motion.max_speed_m_s) p.fail("speed_m_s", "above motion.max_speed_m_s");
    }
    if (kind == TrajectoryKind::kHold) {
      if (w.look == Waypoint::Look::kPath) p.fail("look_at", "a hold needs look_at or yaw_deg");
      if (w.dwell_s || w.speed_m_s) p.fail(w.dwell_s ? "dwell_s" : "speed_m_s", "not used by a hold");
    }
    c.waypoints.push_back(w);
  }
  root.finish();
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
