#pragma once
// What a scene file says, parsed and validated, before any triangle exists: site, air and sky, materials,
// surfaces (primitive or mesh, with a pose), defects and shade regions. sim/scenes/README.md documents the
// YAML keys; each is declared with its field (config::key, common/config/Key.hpp), and SceneLoader.cpp
// adds the rules a key table cannot say (which keys a shape or a defect kind takes, names that refer to
// other entries). Units are in the names.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/config/Key.hpp"
#include "sim/scene/DiurnalCurve.hpp"
#include "sim/scene/SolarPosition.hpp"

namespace thermolio::sim {

constexpr double kSceneMinTemperatureC = -60.0, kSceneMaxTemperatureC = 150.0;
// A point or offset in the world, m.
inline const config::Check<Eigen::Vector3d> kWorldCoordinateM{config::Check<double>{-1e6, 1e6}};

struct Material {
  std::string name = config::key(&name, "name", "", "The material's name (its key under materials)");
  // 8-14 um band, 0..1.
  double emissivity =
      config::key(&emissivity, "emissivity", 0.93, {0.01, 1.0}, "Emissivity, 8-14 um", config::required);
  // LiDAR (905 nm) diffuse reflectance, 0..1.
  double reflectivity = config::key(&reflectivity, "reflectivity", 0.3, {0.0, 1.0},
                                    "LiDAR (905 nm) reflectance", config::required);
  // Glass, polished metal: the reflected part of the radiance is mirror-like.
  bool specular = config::key(&specular, "specular", false, "Mirror-like reflection (glass, polished metal)");
  // Shaded surface temperature over the day.
  DiurnalCurve temperature_c =
      config::custom_key(&temperature_c, "temperature_c", DiurnalCurve(25.0),
                         diurnal_curve_key(kSceneMinTemperatureC, kSceneMaxTemperatureC),
                         "Shaded surface temperature over the day, degC", config::required);
  // Extra degC under full sun at normal incidence (sun at the zenith).
  double sun_response_c = config::key(&sun_response_c, "sun_response_c", 0.0, {0.0, 60.0},
                                      "Extra degC under full sun at normal incidence");
};

enum class SurfaceShape { kBox, kPlane, kCylinder, kSphere, kMesh };

// The structural class a surface belongs to, the truth `thermolio-analyze segment` is scored against (the
// names are those of clients/analyze/segment/SurfaceClass.hpp; the simulator does not link it). "other":
// anything that is none of the classes (lamp posts, planters, trees).
enum class SurfaceComponent { kOther, kGround, kDeck, kWall, kColumn, kStair, kRamp, kWindow, kRailing, kCanopy };
inline const config::Check<SurfaceComponent> kSurfaceComponentNames{{
    {SurfaceComponent::kOther, "other"},
    {SurfaceComponent::kGround, "ground"},
    {SurfaceComponent::kDeck, "deck"},
    {SurfaceComponent::kWall, "wall"},
    {SurfaceComponent::kColumn, "column"},
    {SurfaceComponent::kStair, "stair"},
    {SurfaceComponent::kRamp, "ramp"},
    {SurfaceComponent::kWindow, "window"},
    {SurfaceComponent::kRailing, "railing"},
    {SurfaceComponent::kCanopy, "canopy"},
}};

struct SurfaceSpec {
  std::string name = config::key(&name, "name", "", "Surface name (unique in the scene)", config::required);
  std::string material = config::key(&material, "material", "", "Its material's name", config::required);
  std::size_t material_index = 0;  // of `material` in SceneDescription::materials
  SurfaceShape shape = config::key(&shape, "shape", SurfaceShape::kBox,
                                   {{SurfaceShape::kBox, "box"},
                                    {SurfaceShape::kPlane, "plane"},
                                    {SurfaceShape::kCylinder, "cylinder"},
                                    {SurfaceShape::kSphere, "sphere"},
                                    {SurfaceShape::kMesh, "mesh"}},
                                   "Shape", config::required);
  // Pose of the shape's local frame in the world: x_world = position + R * (scale * x_local), with
  // R = Rz(yaw) * Ry(pitch) * Rx(roll) from rotation_deg = [roll, pitch, yaw].
  Eigen::Vector3d position_m =
      config::key(&position_m, "position_m", Eigen::Vector3d::Zero(), kWorldCoordinateM, "Position, m");
  Eigen::Vector3d rotation_deg = config::key(&rotation_deg, "rotation_deg", Eigen::Vector3d::Zero(),
                                             config::Check<double>{-360.0, 360.0}, "[roll, pitch, yaw], deg");
  // Primitive sizes (all centred on the local origin). box: size_m = x, y, z extents; plane: size_m x, y
  // (normal +z; z is 0); cylinder: radius_m, height_m along local z; sphere: radius_m. Which shape takes
  // which of these keys: SceneLoader.cpp.
  Eigen::Vector3d size_m =
      config::key(&size_m, "size_m", Eigen::Vector3d::Ones(),
                  config::Check<Eigen::Vector3d>(config::Check<double>{1e-4, 1e4}).at_least(2),
                  "Box [x, y, z] or plane [x, y] extents, m");
  double radius_m = config::key(&radius_m, "radius_m", 0.5, {1e-4, 1e4}, "Cylinder or sphere radius, m");
  double height_m = config::key(&height_m, "height_m", 1.0, {1e-4, 1e4}, "Cylinder height, m");
  // Cylinder around its axis (3 ..); sphere: longitude segments (4 ..; latitude: half).
  int segments = config::key(&segments, "segments", 24, {3, 1024}, "Segments around a cylinder or sphere");
  bool caps = config::key(&caps, "caps", true, "Cylinder end discs");
  // The file's path as given; after loading, absolute (resolved against the scene file).
  std::string mesh_path =
      config::key(&mesh_path, "file", "", "Mesh file (OBJ, PLY), relative to the scene file");
  double scale = config::key(&scale, "scale", 1.0, {1e-6, 1e6}, "Mesh scale");
  // Copies along a step: count instances, the k-th shifted by k * repeat_step_m (world frame).
  int repeat_count = config::key(&repeat_count, "repeat.count", 1, {1, 10000}, "Number of copies");
  Eigen::Vector3d repeat_step_m =
      config::key(&repeat_step_m, "repeat.step_m", Eigen::Vector3d::Zero(), kWorldCoordinateM,
                  "Shift from one copy to the next, m", config::required);
  bool casts_shadow = config::key(&casts_shadow, "casts_shadow", true, "Casts a shadow");
  SurfaceComponent component = config::key(&component, "component", SurfaceComponent::kOther,
                                           kSurfaceComponentNames, "Structural class (segmentation truth)");
};

enum class DefectKind { kMoisture, kCrack, kDelamination, kThermalBridge };

// A defect changes the temperature of one surface near a point or a line segment. Its weight is 1 up to
// half_width - edge/2 from the segment, falls smoothly (smoothstep) to 0 at half_width + edge/2, and is 0
// beyond; half_width is radius_m for patches, width_m / 2 for cracks.
struct DefectSpec {
  DefectKind kind = config::key(&kind, "kind", DefectKind::kMoisture,
                                {{DefectKind::kMoisture, "moisture"},
                                 {DefectKind::kCrack, "crack"},
                                 {DefectKind::kDelamination, "delamination"},
                                 {DefectKind::kThermalBridge, "thermal_bridge"}},
                                "Kind of defect", config::required);
  std::string surface =
      config::key(&surface, "surface", "", "The surface it is on (its name)", config::required);
  std::size_t surface_index = 0;  // of `surface` in SceneDescription::surfaces
  // A round patch is given by centre_m (then from_m == to_m == centre_m), a streak or crack by from_m, to_m.
  Eigen::Vector3d centre_m = config::key(&centre_m, "centre_m", Eigen::Vector3d::Zero(), kWorldCoordinateM,
                                         "Centre of a round patch, m");
  Eigen::Vector3d from_m = config::key(&from_m, "from_m", Eigen::Vector3d::Zero(), kWorldCoordinateM,
                                       "Start of a streak or crack, m");
  Eigen::Vector3d to_m =
      config::key(&to_m, "to_m", Eigen::Vector3d::Zero(), kWorldCoordinateM, "End of a streak or crack, m");
  double radius_m = config::key(&radius_m, "radius_m", 0.5, {1e-3, 100.0}, "Patch or streak radius, m");
  double width_m = config::key(&width_m, "width_m", 0.02, {1e-4, 1.0}, "Crack width, m");
  double half_width_m = 0.5;  // radius_m, or width_m / 2 for a crack
  // Default 0.2 radius_m for a patch or streak, width_m / 2 for a crack (at most 1 m).
  double edge_softness_m =
      config::key(&edge_softness_m, "edge_softness_m", 0.1, {0.0, 100.0}, "Width of the soft edge, m");
  // moisture, crack: signed change in degC (wet and cracked concrete is usually colder: negative).
  // thermal_bridge: signed change in degC where a slab, a lintel or a column carries heat through the
  // insulation (warmer outside when the inside is the warmer side, e.g. at night).
  // delamination: the contrast at the warmest time of the day (positive, 0 .. 20); it scales with the heat
  // flow.
  double delta_t_c =
      config::key(&delta_t_c, "delta_t_c", -1.0, {-20.0, 20.0}, "Temperature change, degC", config::required);
  // Only points whose surface normal is within 60 deg of this apply (the face the defect is on); zero: any.
  Eigen::Vector3d normal =
      config::key(&normal, "normal", Eigen::Vector3d::Zero(), config::Check<double>{-1.0, 1.0},
                  "Normal of the face it is on (normalised); zero: any");
};

// Where the sun is (partly) blocked without geometry to cast the shadow: an axis-aligned world box, active
// between two times of day.
struct ShadeRegion {
  std::string name = config::key(&name, "name", "", "Name", config::required);
  Eigen::Vector3d min_m = config::key(&min_m, "min_m", Eigen::Vector3d::Zero(), kWorldCoordinateM,
                                      "Lower corner, m", config::required);
  Eigen::Vector3d max_m = config::key(&max_m, "max_m", Eigen::Vector3d::Zero(), kWorldCoordinateM,
                                      "Upper corner, m", config::required);
  // [from_h, to_h]: active for from_h <= t < to_h (wrapping past midnight when from_h > to_h).
  std::array<double, 2> hours =
      config::key(&hours, "hours", {0.0, 24.0}, config::Check<double>{0.0, 24.0}, "[from_h, to_h], h");
  // Fraction of the direct sun still arriving (0 full shade, 0.3 dappled).
  double sun_fraction =
      config::key(&sun_fraction, "sun_fraction", 0.0, {0.0, 1.0}, "Fraction of the sun arriving");
  // The shade sets in and lifts linearly over this long at both ends (a shadow edge sweeping across), so the
  // temperature never jumps in time; 0: at once.
  double fade_h = config::key(&fade_h, "fade_h", 0.0, {0.0, 12.0}, "Fade in and out, h");
};

struct SceneDescription {
  std::string file;  // where it came from (for messages)
  std::string name = config::key(&name, "name", "", "Scene name", config::required);
  SiteLocation location = config::group(&location, "location");
  DiurnalCurve ambient_temperature_c = config::custom_key(
      &ambient_temperature_c, "ambient_temperature_c", DiurnalCurve(28.0),
      diurnal_curve_key(kSceneMinTemperatureC, kSceneMaxTemperatureC), "Air temperature, degC");
  // Effective radiometric temperature of the sky, what a ray hitting nothing sees (clear summer skies are
  // 10-20 degC colder than the air).
  DiurnalCurve sky_temperature_c =
      config::custom_key(&sky_temperature_c, "sky_temperature_c", DiurnalCurve(15.0),
                         diurnal_curve_key(-100.0, kSceneMaxTemperatureC), "Sky temperature, degC");
  // In the file a mapping from material names to materials; surfaces name their material.
  std::vector<Material> materials = config::group_list(&materials, "materials", config::required, "name");
  std::vector<SurfaceSpec> surfaces = config::group_list(&surfaces, "surfaces", config::required);
  std::vector<DefectSpec> defects = config::group_list(&defects, "defects");
  std::vector<ShadeRegion> shade_regions = config::group_list(&shade_regions, "shade_regions");
};

}  // namespace thermolio::sim
