#pragma once
// The one error a scene raises: a scene file (or mesh) that is malformed, names an unknown key, has a value
// of the wrong type or out of range, or points at a mesh that cannot be read. The message always starts
// with the file and the key, e.g. "overpass.yaml: key 'surfaces[2].size_m': expected 3 numbers".
#include <stdexcept>
#include <string>

namespace thermolio::sim {

class SceneError : public std::runtime_error {
 public:
  SceneError(std::string file, std::string key, const std::string& message);
  const std::string& file() const noexcept { return file_; }
  // Dotted key path with list indices ("defects[0].radius_m"); empty when the problem is the file itself.
  const std::string& key() const noexcept { return key_; }

 private:
  std::string file_;
  std::string key_;
};

}  // namespace thermolio::sim
