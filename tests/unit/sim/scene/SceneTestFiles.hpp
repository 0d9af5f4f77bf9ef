#pragma once
// Scratch scene and mesh files for the tests, in a fresh folder per test process.
#include <filesystem>
#include <string>

namespace thermolio::sim::test {

// A folder unique to this process (created on first use).
std::filesystem::path scratch_dir();
// Writes text to scratch_dir()/name and returns the full path.
std::string write_file(const std::string& name, const std::string& text);
// A shipped scene file: <source>/sim/scenes/<name>.yaml.
std::string shipped_scene(const std::string& name);

// Materials block every test scene can start from: "stone" (emissivity 0.9, reflectivity 0.4, constant
// 20 degC, sun_response_c 10) and "cold" (constant 5 degC, no sun response).
std::string basic_materials();

}  // namespace thermolio::sim::test
