#include "sim/scene/SceneLoader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <unordered_map>

#include "sim/scene/SceneError.hpp"

#ifndef THERMOLIO_SCENE_DIR
#define THERMOLIO_SCENE_DIR ""
#endif

namespace thermolio::sim {
namespace {

std::string describe(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// A YAML mapping whose keys are consumed one by one; finish() rejects whatever nobody asked for.
class Fields {
 public:
  Fields(const YAML::Node& node, std::string file, std::string path)
      : node_(node), file_(std::move(file)), path_(std::move(path)) {
    if (!node_.IsMap()) fail(path_, "expected a mapping of keys");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& message) const {
    throw SceneError(file_, key, message);
  }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  const std::string& file() const { return file_; }

  bool has(const std::string& k) {
    used_.insert(k);
    return static_cast<bool>(node_[k]);
  }
  YAML::Node get(const std::string& k) {
    used_.insert(k);
    return node_[k];
  }
  YAML::Node required(const std::string& k) {
    YAML::Node n = get(k);
    if (!n) fail(key(k), "required key is missing");
    return n;
  }

  double number(const std::string& k, double def, double min, double max, bool is_required = false) {
    YAML::Node n = is_required ? required(k) : get(k);
    if (!n) return def;
    const double v = as_number(n, key(k));
    check_range(v, min, max, key(k));
    return v;
  }
  int integer(const std::string& k, int def, int min, int max) {
    YAML::Node n = get(k);
    if (!n) return def;
    int v = 0;
    if (!n.IsScalar() || !YAML::convert<int>::decode(n, v)) fail(key(k), "expected an integer");
    if (v < min || v > max)
      fail(key(k), "value " + std::to_string(v) + " is out of range; allowed " + std::to_string(min) +
                       " .. " + std::to_string(max));
    return v;
  }
  bool boolean(const std::string& k, bool def) {
    YAML::Node n = get(k);
    if (!n) return def;
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key(k), "expected true or false");
    return v;
  }
  std::string string(const std::string& k, bool is_required, const std::string& def = {}) {
    YAML::Node n = is_required ? required(k) : get(k);
    if (!n) return def;
    if (!n.IsScalar()) fail(key(k), "expected a string");
    return n.Scalar();
  }
  Eigen::Vector3d vec3(const std::string& k, const Eigen::Vector3d& def, bool is_required = false,
                       double min = -1e6, double max = 1e6) {
    YAML::Node n = is_required ? required(k) : get(k);
    if (!n) return def;
    if (!n.IsSequence() || n.size() != 3) fail(key(k), "expected a list of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      v[i] = as_number(n[i], key(k));
      check_range(v[i], min, max, key(k));
    }
    return v;
  }
  // A number (constant) or a list of [hour, value] pairs.
  DiurnalCurve curve(const std::string& k, const DiurnalCurve& def, double min, double max) {
    YAML::Node n = get(k);
    if (!n) return def;
    if (n.IsScalar()) {
      const double v = as_number(n, key(k));
      check_range(v, min, max, key(k));
      return DiurnalCurve(v);
    }
    if (!n.IsSequence() || n.size() == 0)
      fail(key(k), "expected a number or a list of [hour, value] pairs");
    std::vector<DiurnalCurve::Point> points;
    std::set<double> hours;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const std::string item = key(k) + "[" + std::to_string(i) + "]";
      if (!n[i].IsSequence() || n[i].size() != 2) fail(item, "expected a pair [hour, value]");
      const double h = as_number(n[i][0], item);
      if (!(h >= 0.0 && h < 24.0)) fail(item, "hour " + describe(h) + " is out of range; allowed 0 .. <24");
      if (!hours.insert(h).second) fail(item, "hour " + describe(h) + " is given twice");
      const double v = as_number(n[i][1], item);
      check_range(v, min, max, item);
      points.push_back({h, v});
    }
    return DiurnalCurve(std::move(points));
  }

  void finish() const {
    for (auto it = node_.begin(); it != node_.end(); ++it) {
      const std::string k = it->first.as<std::string>();
      if (!used_.count(k)) fail(key(k), "unknown key");
    }
  }

 private:
  double as_number(const YAML::Node& n, const std::string& k) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(k, "expected a number");
    return v;
  }
  void check_range(double v, double min, double max, const std::string& k) const {
    if (!(v >= min && v <= max))
      fail(k, "value " + describe(v) + " is out of range; allowed " + describe(min) + " .. " + describe(max));
  }

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::set<std::string> used_;
};

constexpr double kTempMinC = -60.0, kTempMaxC = 150.0;

Material parse_material(Fields& f, const std::string& name) {
  Material m;
  m.name = name;
  m.emissivity = f.number("emissivity", m.emissivity, 0.01, 1.0, true);
  m.reflectivity = f.number("reflectivity", m.reflectivity, 0.0, 1.0, true);
  m.specular = f.boolean("specular", false);
  if (!f.has("temperature_c")) f.fail(f.key("temperature_c"), "required key is missing");
  m.temperature_c = f.curve("temperature_c", m.temperature_c, kTempMinC, kTempMaxC);
  m.sun_response_c = f.number("sun_response_c", 0.0, 0.0, 60.0);
  f.finish();
  return m;
}

SurfaceSpec parse_surface(Fields& f, const std::unordered_map<std::string, std::size_t>& materials,
                          const std::string& base_dir) {
  SurfaceSpec s;
  s.name = f.string("name", true);
  const std::string material = f.string("material", true);
  const auto m = materials.find(material);
  if (m == materials.end()) f.fail(f.key("material"), "unknown material '" + material + "'");
  s.material_index = m->second;
  const std::string shape = f.string("shape", true);
  s.position_m = f.vec3("position_m", s.position_m);
  s.rotation_deg = f.vec3("rotation_deg", s.rotation_deg, false, -360.0, 360.0);
  s.casts_shadow = f.boolean("casts_shadow", true);
  if (f.has("repeat")) {
    Fields r(f.get("repeat"), f.file(), f.key("repeat"));
    s.repeat_count = r.integer("count", 1, 1, 10000);
    s.repeat_step_m = r.vec3("step_m", s.repeat_step_m, true);
    r.finish();
  }
  constexpr double kMinSize = 1e-4, kMaxSize = 1e4;
  if (shape == "box") {
    s.shape = SurfaceShape::kBox;
    s.size_m = f.vec3("size_m", s.size_m, true, kMinSize, kMaxSize);
  } else if (shape == "plane") {
    s.shape = SurfaceShape::kPlane;
    YAML::Node n = f.required("size_m");
    if (!n.IsSequence() || n.size() != 2) f.fail(f.key("size_m"), "expected a list of 2 numbers");
    for (int i = 0; i < 2; ++i) {
      double v = 0.0;
      if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !(v >= kMinSize && v <= kMaxSize))
        f.fail(f.key("size_m"), "expected 2 numbers in " + describe(kMinSize) + " .. " + describe(kMaxSize));
      s.size_m[i] = v;
    }
    s.size_m.z() = 0.0;
  } else if (shape == "cylinder") {
    s.shape = SurfaceShape::kCylinder;
    s.radius_m = f.number("radius_m", s.radius_m, kMinSize, kMaxSize, true);
    s.height_m = f.number("height_m", s.height_m, kMinSize, kMaxSize, true);
    s.segments = f.integer("segments", 24, 3, 1024);
    s.caps = f.boolean("caps", true);
  } else if (shape == "sphere") {
    s.shape = SurfaceShape::kSphere;
    s.radius_m = f.number("radius_m", s.radius_m, kMinSize, kMaxSize, true);
    s.segments = f.integer("segments", 24, 4, 1024);
  } else if (shape == "mesh") {
    s.shape = SurfaceShape::kMesh;
    const std::string file = f.string("file", true);
    std::filesystem::path p(file);
    if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
    if (!std::filesystem::is_regular_file(p)) f.fail(f.key("file"), "mesh file '" + p.string() + "' not found");
    s.mesh_path = p.lexically_normal().string();
    s.scale = f.number("scale", 1.0, 1e-6, 1e6);
  } else {
    f.fail(f.key("shape"), "unknown shape '" + shape + "'; allowed box, plane, cylinder, sphere, mesh");
  }
  f.finish();
  return s;
}

DefectSpec parse_defect(Fields& f, const std::unordered_map<std::string, std::size_t>& surfaces) {
  DefectSpec d;
  const std::string kind = f.string("kind", true);
  const std::string surface = f.string("surface", true);
  const auto s = surfaces.find(surface);
  if (s == surfaces.end()) f.fail(f.key("surface"), "unknown surface '" + surface + "'");
  d.surface_index = s->second;
  d.normal = f.vec3("normal", d.normal, false, -1.0, 1.0);
  if (d.normal.norm() > 0.0) d.normal.normalize();
  if (kind == "moisture" || kind == "delamination") {
    d.kind = kind == "moisture" ? DefectKind::kMoisture : DefectKind::kDelamination;
    // A round patch at centre_m, or a streak (water running down a wall) from from_m to to_m.
    if (f.has("centre_m")) {
      if (f.has("from_m") || f.has("to_m")) f.fail(f.key("centre_m"), "give either centre_m or from_m and to_m");
      d.from_m = d.to_m = f.vec3("centre_m", d.from_m, true);
    } else {
      d.from_m = f.vec3("from_m", d.from_m, true);
      d.to_m = f.vec3("to_m", d.to_m, true);
    }
    d.half_width_m = f.number("radius_m", 0.5, 1e-3, 100.0, true);
    d.edge_softness_m = f.number("edge_softness_m", 0.2 * d.half_width_m, 0.0, 100.0);
    if (d.kind == DefectKind::kMoisture)
      d.delta_t_c = f.number("delta_t_c", -1.0, -20.0, 20.0, true);
    else
      d.delta_t_c = f.number("delta_t_c", 1.0, 0.0, 20.0, true);
  } else if (kind == "crack") {
    d.kind = DefectKind::kCrack;
    d.from_m = f.vec3("from_m", d.from_m, true);
    d.to_m = f.vec3("to_m", d.to_m, true);
    d.half_width_m = 0.5 * f.number("width_m", 0.02, 1e-4, 1.0);
    d.edge_softness_m = f.number("edge_softness_m", d.half_width_m, 0.0, 1.0);
    d.delta_t_c = f.number("delta_t_c", -1.0, -20.0, 20.0, true);
  } else {
    f.fail(f.key("kind"), "unknown defect kind '" + kind + "'; allowed moisture, crack, delamination");
  }
  if (d.edge_softness_m > 2.0 * d.half_width_m)
    f.fail(f.key("edge_softness_m"), "must not exceed the defect's full width (" +
                                         describe(2.0 * d.half_width_m) + " m)");
  f.finish();
  return d;
}

ShadeRegion parse_shade(Fields& f) {
  ShadeRegion r;
  r.name = f.string("name", true);
  r.min_m = f.vec3("min_m", r.min_m, true);
  r.max_m = f.vec3("max_m", r.max_m, true);
  if ((r.max_m.array() <= r.min_m.array()).any()) f.fail(f.key("max_m"), "must exceed min_m on every axis");
  if (f.has("hours")) {
    YAML::Node n = f.get("hours");
    if (!n.IsSequence() || n.size() != 2) f.fail(f.key("hours"), "expected [from_h, to_h]");
    double v[2] = {0.0, 0.0};
    for (int i = 0; i < 2; ++i)
      if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v[i]) || !(v[i] >= 0.0 && v[i] <= 24.0))
        f.fail(f.key("hours"), "expected two hours in 0 .. 24");
    r.from_h = v[0];
    r.to_h = v[1];
  }
  r.sun_fraction = f.number("sun_fraction", 0.0, 0.0, 1.0);
  r.fade_h = f.number("fade_h", 0.0, 0.0, 12.0);
  f.finish();
  return r;
}

YAML::Node sequence(Fields& f, const std::string& k) {
  YAML::Node n = f.get(k);
  if (!n) return YAML::Node(YAML::NodeType::Sequence);
  if (!n.IsSequence()) f.fail(f.key(k), "expected a list");
  return n;
}

}  // namespace

SceneDescription parse_scene_description(std::string_view yaml_text, const std::string& source,
                                         const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml_text));
  } catch (const YAML::Exception& e) {
    throw SceneError(source, "", std::string("not valid YAML: ") + e.what());
  }
  Fields top(root, source, "");
  SceneDescription scene;
  scene.file = source;
  scene.name = top.string("name", true);

  if (top.has("location")) {
    Fields l(top.get("location"), source, "location");
    SiteLocation& loc = scene.location;
    loc.latitude_deg = l.number("latitude_deg", loc.latitude_deg, -90.0, 90.0);
    loc.longitude_deg = l.number("longitude_deg", loc.longitude_deg, -180.0, 180.0);
    loc.day_of_year = l.integer("day_of_year", loc.day_of_year, 1, 366);
    loc.year = l.integer("year", loc.year, 1901, 2099);
    loc.utc_offset_h = l.number("utc_offset_h", loc.utc_offset_h, -14.0, 14.0);
    loc.world_x_bearing_deg = l.number("world_x_bearing_deg", loc.world_x_bearing_deg, -360.0, 360.0);
    l.finish();
  }
  scene.ambient_temperature_c =
      top.curve("ambient_temperature_c", scene.ambient_temperature_c, kTempMinC, kTempMaxC);
  scene.sky_temperature_c = top.curve("sky_temperature_c", scene.sky_temperature_c, -100.0, kTempMaxC);

  std::unordered_map<std::string, std::size_t> material_index;
  {
    YAML::Node n = top.required("materials");
    if (!n.IsMap() || n.size() == 0) top.fail("materials", "expected a mapping of material names");
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string name = it->first.as<std::string>();
      Fields m(it->second, source, "materials." + name);
      material_index[name] = scene.materials.size();
      scene.materials.push_back(parse_material(m, name));
    }
  }
  std::unordered_map<std::string, std::size_t> surface_index;
  {
    YAML::Node n = top.required("surfaces");
    if (!n.IsSequence() || n.size() == 0) top.fail("surfaces", "expected a non-empty list");
    for (std::size_t i = 0; i < n.size(); ++i) {
      Fields s(n[i], source, "surfaces[" + std::to_string(i) + "]");
      SurfaceSpec spec = parse_surface(s, material_index, base_dir);
      if (!surface_index.emplace(spec.name, scene.surfaces.size()).second)
        s.fail(s.key("name"), "surface name '" + spec.name + "' is used twice");
      scene.surfaces.push_back(std::move(spec));
    }
  }
  {
    YAML::Node n = sequence(top, "defects");
    for (std::size_t i = 0; i < n.size(); ++i) {
      Fields d(n[i], source, "defects[" + std::to_string(i) + "]");
      scene.defects.push_back(parse_defect(d, surface_index));
    }
  }
  {
    YAML::Node n = sequence(top, "shade_regions");
    for (std::size_t i = 0; i < n.size(); ++i) {
      Fields r(n[i], source, "shade_regions[" + std::to_string(i) + "]");
      scene.shade_regions.push_back(parse_shade(r));
    }
  }
  top.finish();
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
