#pragma once
// The error of every configuration reader: names the source (a file, "set KEY", a command-line option), the
// key and what was wrong or what is allowed.
#include <stdexcept>
#include <string>

namespace thermolio::config {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string source, std::string key, std::string message);
  const std::string& source() const noexcept { return source_; }
  const std::string& key() const noexcept { return key_; }
  const std::string& reason() const noexcept { return reason_; }  // the message without source and key

 private:
  std::string source_;
  std::string key_;
  std::string reason_;
};

// A value a Config's own checks refuse (a key's declared range, or a rule across keys), thrown by a
// component's validate() for a Config built in code or loaded: an std::invalid_argument that names the key
// ("lio.map.voxel_size_m"), so that a reader of a file can report it as that key.
class KeyRefused : public std::invalid_argument {
 public:
  KeyRefused(std::string key, std::string reason)
      : std::invalid_argument(key + ": " + reason), key_(std::move(key)), reason_(std::move(reason)) {}
  const std::string& key() const noexcept { return key_; }
  const std::string& reason() const noexcept { return reason_; }

 private:
  std::string key_;
  std::string reason_;
};

}  // namespace thermolio::config
