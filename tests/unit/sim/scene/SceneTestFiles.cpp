#include "tests/unit/sim/scene/SceneTestFiles.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "tests/unit/support/SourceDir.hpp"

namespace thermolio::sim::test {

std::filesystem::path scratch_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("thermolio_sim_scene_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

std::string write_file(const std::string& name, const std::string& text) {
  const auto path = scratch_dir() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return path.string();
}

std::string shipped_scene(const std::string& name) {
  return thermolio::test::source_path("sim/scenes/" + name + ".yaml");
}

std::string basic_materials() {
  return R"(materials:
  stone:
    emissivity: 0.9
    reflectivity: 0.4
    temperature_c: 20
    sun_response_c: 10
  cold:
    emissivity: 0.95
    reflectivity: 0.2
    temperature_c: 5
)";
}

}  // namespace thermolio::sim::test
