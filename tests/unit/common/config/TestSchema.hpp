#pragma once
// A small configuration with one key of every kind, nested groups, runtime and non-runtime keys, and the
// defaults kept apart (kDefaults) so that tests compare against values the schema never touched.
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "common/config/ConfigSchema.hpp"

namespace thermolio::config::testing {

// Keys nested two levels deep: limits.inner.depth_m, limits.speed_m_s.
struct InnerLimits {
  int64_t depth_m = key(&depth_m, "depth_m", 2, {1, 100}, "Depth limit in metres");
  bool operator==(const InnerLimits&) const = default;
};
struct Limits {
  InnerLimits inner = group(&inner, "inner");
  double speed_m_s = key(&speed_m_s, "speed_m_s", 1.25, {0.0, 10.0}, "Speed limit in metres per second");
  bool operator==(const Limits&) const = default;
};

inline bool is_short_code(const std::string& v) {
  if (v.empty() || v.size() > 4) return false;
  for (char c : v) {
    if (c < 'a' || c > 'z') return false;
  }
  return true;
}

struct WidgetConfig {
  std::string name = key(&name, "name", "rig", "Widget name");
  int64_t count = key(&count, "count", 3, {0, 10}, "Number of widgets");
  int64_t offset = key(&offset, "offset", 0, {-5, 5}, "Signed offset");
  double gain = key(&gain, "gain", 0.5, {0.05, 2.5}, "Amplifier gain", runtime);
  bool enabled = key(&enabled, "enabled", false, "Whether the widget runs");
  std::vector<std::string> tags = key(&tags, "tags", {"alpha"}, "Free-form tags");
  std::string level = key(&level, "level", "info", {"trace", "info", "error"}, "Verbosity", runtime);
  std::string code = key(&code, "code", "ab", {"1..4 lower-case letters", is_short_code}, "Short code");
  Limits limits = group(&limits, "limits");

  bool operator==(const WidgetConfig&) const = default;
  // For gtest messages: the fields as C++ literals would show them (escapes visible).
  friend void PrintTo(const WidgetConfig& c, std::ostream* out) {
    const auto str = [](const std::string& s) {
      std::string r = "\"";
      for (char ch : s) r += ch == '\n' ? std::string("\\n") : std::string(1, ch);
      return r + "\"";
    };
    out->precision(17);
    *out << "{name=" << str(c.name) << " count=" << c.count << " offset=" << c.offset << " gain=" << c.gain
         << " enabled=" << c.enabled << " tags=[";
    for (const auto& t : c.tags) *out << str(t) << ",";
    *out << "] level=" << str(c.level) << " code=" << str(c.code) << " depth_m=" << c.limits.inner.depth_m
         << " speed_m_s=" << c.limits.speed_m_s << "}";
  }

  ConfigSchema schema() {
    ConfigSchema s;
    s.add_group("", this);
    return s;
  }
};

// A WidgetConfig as declared, to compare against.
inline const WidgetConfig kDefaults{};

// Loads `yaml` into a fresh WidgetConfig; returns the ConfigError's text ("" when it loaded).
struct LoadOutcome {
  WidgetConfig config;
  bool failed = false;
  std::string message;
  std::string source;
  std::string key;
};

inline LoadOutcome load(const std::string& yaml, const std::string& source = "test.yaml") {
  LoadOutcome out;
  ConfigSchema schema = out.config.schema();
  try {
    schema.load_yaml(yaml, source);
  } catch (const ConfigError& e) {
    out.failed = true;
    out.message = e.what();
    out.source = e.source();
    out.key = e.key();
  }
  return out;
}

}  // namespace thermolio::config::testing
