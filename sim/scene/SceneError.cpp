#include "sim/scene/SceneError.hpp"

#include <utility>

namespace thermolio::sim {
namespace {
std::string compose(const std::string& file, const std::string& key, const std::string& message) {
  if (key.empty()) return file + ": " + message;
  return file + ": key '" + key + "': " + message;
}
}  // namespace

SceneError::SceneError(std::string file, std::string key, const std::string& message)
    : std::runtime_error(compose(file, key, message)), file_(std::move(file)), key_(std::move(key)) {}

}  // namespace thermolio::sim
