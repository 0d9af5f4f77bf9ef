#pragma once
// Strict reading of hand-written YAML files: every read names the dotted key, wrong types and bad values
// throw config::ConfigError(file, key, why), and finish() rejects every key that nobody read, so a misspelt
// key is an error instead of a silently ignored line.
//
// Only the trajectory reader (sim/trajectory/TrajectoryConfig.cpp) still uses it; the rig file, the true
// clocks and scene files declare their keys with their structs and read through config::ConfigSchema, as
// trajectories should too (issue 11.1) — then this file goes.
//
//   StrictMap root(YAML::LoadFile(path), path);
//   double fx = root.map("camera").map("intrinsics").number("fx_px");
//   root.finish();   // also finishes the child maps it handed out
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/config/ConfigSchema.hpp"

namespace thermolio::rig {

using config::ConfigError;

// Parses YAML text; a syntax error becomes a ConfigError naming the source (and the line).
YAML::Node parse_yaml_text(const std::string& text, const std::string& source);
// Reads and parses a file; unreadable -> ConfigError naming the path.
YAML::Node parse_yaml_file(const std::string& path);

class StrictMap {
 public:
  // `node` must be a mapping (a null node counts as an empty mapping only if allow_null); `path` is the
  // dotted key of this mapping ("" for the document root).
  StrictMap(YAML::Node node, std::string source, std::string path = "", bool allow_null = false);

  const std::string& source() const;
  std::string key_path(const std::string& key) const;
  bool has(const std::string& key) const;

  // Required values (absent -> error). Numbers must be finite.
  double number(const std::string& key) const;
  int64_t integer(const std::string& key) const;
  std::string string(const std::string& key) const;
  bool boolean(const std::string& key) const;
  // A list of exactly `count` finite numbers (count 0: any length >= 1).
  std::vector<double> numbers(const std::string& key, std::size_t count = 0) const;
  // A list of numbers whose length is one of `allowed_counts`.
  std::vector<double> numbers_any_of(const std::string& key, std::vector<std::size_t> allowed_counts) const;

  std::optional<double> optional_number(const std::string& key) const;
  std::optional<std::string> optional_string(const std::string& key) const;
  double number_or(const std::string& key, double fallback) const;
  std::string string_or(const std::string& key, const std::string& fallback) const;

  // The raw node, marking the key as read (for values of several possible types).
  YAML::Node raw(const std::string& key) const;
  // A nested mapping, checked by this map's finish().
  StrictMap map(const std::string& key) const;
  // A list of mappings; element i is named "key[i]".
  std::vector<StrictMap> map_list(const std::string& key) const;

  // Throws for the first key of this mapping (or of any map handed out by map()/map_list()) not read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& why) const;

 private:
  struct State;
  YAML::Node required(const std::string& key) const;
  std::shared_ptr<State> state_;
};

}  // namespace thermolio::rig
