#include "sim/scene/SceneLoader.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/config/ConfigSchema.hpp"
#include "sim/scene/SceneError.hpp"

#ifndef THERMOLIO_SCENE_DIR
#define THERMOLIO_SCENE_DIR ""
#endif

namespace thermolio::sim {
namespace {

// The keys read from the file (config::ConfigSchema::given()), and the error naming one of them.
struct Given {
  const std::string& file;
  const std::map<std::string, std::size_t, std::less<>>& keys;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw SceneError(file, key, message);
  }
  bool has(const std::string& key) const { return keys.count(key) != 0; }
  void require(const std::string& key) const {
    if (!has(key)) fail(key, "required key is missing");
  }
  // Refuses a key its entry's shape or kind does not take.
  void refuse(const std::string& key, const std::string& entry) const {
    if (has(key)) fail(key, "unknown key for " + entry);
  }
};

// The keys only some shapes take: which of them each shape requires and which it allows.
struct ShapeKeys {
  const char* name;
  std::vector<std::string> required, optional;
};
const ShapeKeys kShapeKeys[] = {
    {"box", {"size_m"}, {}},
    {"plane", {"size_m"}, {}},
    {"cylinder", {"radius_m", "height_m"}, {"segments", "caps"}},
    {"sphere", {"radius_m"}, {"segments"}},
    {"mesh", {"file"}, {"scale"}},
};

void check_surface(SurfaceSpec& s, const std::string& at, const Given& given,
                   const std::vector<Material>& materials, const std::string& base_dir) {
  const auto m = std::find_if(materials.begin(), materials.end(),
                              [&](const Material& x) { return x.name == s.material; });
  if (m == materials.end()) given.fail(at + ".material", "unknown material '" + s.material + "'");
  s.material_index = static_cast<std::size_t>(m - materials.begin());
  const ShapeKeys& shape = kShapeKeys[static_cast<int>(s.shape)];
  for (const char* k : {"size_m", "radius_m", "height_m", "segments", "caps", "file", "scale"}) {
    const auto takes = [&](const std::vector<std::string>& keys) {
      return std::find(keys.begin(), keys.end(), k) != keys.end();
    };
    if (takes(shape.required)) given.require(at + "." + k);
    if (!takes(shape.required) && !takes(shape.optional))
      given.refuse(at + "." + k, std::string("shape ") + shape.name);
  }
  if (s.shape == SurfaceShape::kBox || s.shape == SurfaceShape::kPlane) {
    const std::size_t count = s.shape == SurfaceShape::kBox ? 3 : 2;
    const std::size_t got = given.keys.find(at + ".size_m")->second;
    if (got != count)
      given.fail(at + ".size_m",
                 "expected a list of " + std::to_string(count) + " numbers, got " + std::to_string(got));
    if (s.shape == SurfaceShape::kPlane) s.size_m.z() = 0.0;
  }
  if (s.shape == SurfaceShape::kSphere && s.segments < 4)
    given.fail(at + ".segments",
               "value " + std::to_string(s.segments) + " is out of range; allowed 4 .. 1024");
  if (s.shape == SurfaceShape::kMesh) {
    std::filesystem::path p(s.mesh_path);
    if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
    if (!std::filesystem::is_regular_file(p))
      given.fail(at + ".file", "mesh file '" + p.string() + "' not found");
    s.mesh_path = p.lexically_normal().string();
  }
}

void check_defect(DefectSpec& d, const std::string& at, const Given& given,
                  const std::vector<SurfaceSpec>& surfaces) {
  const auto s = std::find_if(surfaces.begin(), surfaces.end(),
                              [&](const SurfaceSpec& x) { return x.name == d.surface; });
  if (s == surfaces.end()) given.fail(at + ".surface", "unknown surface '" + d.surface + "'");
  d.surface_index = static_cast<std::size_t>(s - surfaces.begin());
  if (d.normal.norm() > 0.0) d.normal.normalize();
  if (d.kind == DefectKind::kCrack) {
    for (const char* k : {"centre_m", "radius_m"}) given.refuse(at + "." + k, "a crack");
    given.require(at + ".from_m");
    given.require(at + ".to_m");
    d.half_width_m = 0.5 * d.width_m;
    if (!given.has(at + ".edge_softness_m")) d.edge_softness_m = d.half_width_m;
    if (d.edge_softness_m > 1.0)
      given.fail(at + ".edge_softness_m",
                 "value " + config::format_value(d.edge_softness_m) + " is out of range; allowed 0.0 .. 1.0");
  } else {
    // A round patch at centre_m, or a streak (water running down a wall) from from_m to to_m.
    given.refuse(at + ".width_m", d.kind == DefectKind::kMoisture       ? "moisture"
                                  : d.kind == DefectKind::kThermalBridge ? "a thermal bridge"
                                                                         : "a delamination");
    if (given.has(at + ".centre_m")) {
      if (given.has(at + ".from_m") || given.has(at + ".to_m"))
        given.fail(at + ".centre_m", "give either centre_m or from_m and to_m");
      d.from_m = d.to_m = d.centre_m;
    } else {
      given.require(at + ".from_m");
      given.require(at + ".to_m");
    }
    given.require(at + ".radius_m");
    d.half_width_m = d.radius_m;
    if (!given.has(at + ".edge_softness_m")) d.edge_softness_m = 0.2 * d.half_width_m;
    if (d.kind == DefectKind::kDelamination && d.delta_t_c < 0.0)
      given.fail(at + ".delta_t_c", "value " + config::format_value(d.delta_t_c) +
                                        " is out of range; allowed 0.0 .. 20.0 (a delamination is warmer)");
  }
  if (d.edge_softness_m > 2.0 * d.half_width_m)
    given.fail(at + ".edge_softness_m", "must not exceed the defect's full width (" +
                                            config::format_value(2.0 * d.half_width_m) + " m)");
}

}  // namespace

SceneDescription parse_scene_description(std::string_view yaml_text, const std::string& source,
                                         const std::string& base_dir) {
  SceneDescription scene;
  config::ConfigSchema schema;
  schema.add_group("", &scene);
  try {
    schema.load_yaml(yaml_text, source);
  } catch (const config::ConfigError& e) {
    throw SceneError(e.source(), e.key(), e.reason());
  }
  scene.file = source;
  const Given given{source, schema.given()};
  if (scene.materials.empty()) given.fail("materials", "expected a mapping of material names");
  if (scene.surfaces.empty()) given.fail("surfaces", "expected a non-empty list");
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    const std::string at = "surfaces[" + std::to_string(i) + "]";
    check_surface(scene.surfaces[i], at, given, scene.materials, base_dir);
    for (std::size_t j = 0; j < i; ++j) {
      if (scene.surfaces[j].name == scene.surfaces[i].name)
        given.fail(at + ".name", "surface name '" + scene.surfaces[i].name + "' is used twice");
    }
  }
  for (std::size_t i = 0; i < scene.defects.size(); ++i)
    check_defect(scene.defects[i], "defects[" + std::to_string(i) + "]", given, scene.surfaces);
  for (std::size_t i = 0; i < scene.shade_regions.size(); ++i) {
    const ShadeRegion& r = scene.shade_regions[i];
    if ((r.max_m.array() <= r.min_m.array()).any())
      given.fail("shade_regions[" + std::to_string(i) + "].max_m", "must exceed min_m on every axis");
  }
  return scene;
}

SceneDescription load_scene_description(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path, "", "cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string base = std::filesystem::path(path).parent_path().string();
  return parse_scene_description(text.str(), path, base.empty() ? "." : base);
}

std::string resolve_scene_path(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos ||
      (name_or_path.size() > 5 && name_or_path.ends_with(".yaml")))
    return name_or_path;
  std::string dir = THERMOLIO_SCENE_DIR;
  if (const char* env = std::getenv("THERMOLIO_SCENE_DIR"); env && *env) dir = env;
  return (std::filesystem::path(dir) / (name_or_path + ".yaml")).string();
}

}  // namespace thermolio::sim
