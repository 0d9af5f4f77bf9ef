#pragma once
// What a scene file says, parsed and validated, before any triangle exists: site, air and sky, materials,
// surfaces (primitive or mesh, with a pose), defects and shade regions. sim/scenes/README.md documents the
// YAML keys these fields come from; units are in the names.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/scene/DiurnalCurve.hpp"
#include "sim/scene/SolarPosition.hpp"

namespace thermolio::sim {

struct Material {
  std::string name;
  double emissivity = 0.93;         // 8-14 um band, 0..1
  double reflectivity = 0.3;        // LiDAR (905 nm) diffuse reflectance, 0..1
  bool specular = false;            // glass, polished metal: the reflected part of the radiance is mirror-like
  DiurnalCurve temperature_c{25.0};  // shaded surface temperature over the day
  double sun_response_c = 0.0;      // extra degC under full sun at normal incidence (sun at the zenith)
};

enum class SurfaceShape { kBox, kPlane, kCylinder, kSphere, kMesh };

struct SurfaceSpec {
  std::string name;
  std::size_t material_index = 0;
  SurfaceShape shape = SurfaceShape::kBox;
  // Pose of the shape's local frame in the world: x_world = position + R * (scale * x_local), with
  // R = Rz(yaw) * Ry(pitch) * Rx(roll) from rotation_deg = [roll, pitch, yaw].
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();
  // Primitive sizes (all centred on the local origin). box: size_m = x, y, z extents; plane: size_m x, y
  // (normal +z); cylinder: radius_m, height_m along local z; sphere: radius_m.
  Eigen::Vector3d size_m = Eigen::Vector3d::Ones();
  double radius_m = 0.5;
  double height_m = 1.0;
  int segments = 24;        // cylinder around its axis; sphere: longitude segments (latitude: half)
  bool caps = true;         // cylinder end discs
  std::string mesh_path;    // absolute, resolved against the scene file
  double scale = 1.0;       // mesh only
  // Copies along a step: count instances, the k-th shifted by k * repeat_step_m (world frame).
  int repeat_count = 1;
  Eigen::Vector3d repeat_step_m = Eigen::Vector3d::Zero();
  bool casts_shadow = true;
};

enum class DefectKind { kMoisture, kCrack, kDelamination };

// A defect changes the temperature of one surface near a point or a line segment. Its weight is 1 up to
// half_width - edge/2 from the segment, falls smoothly (smoothstep) to 0 at half_width + edge/2, and is 0
// beyond; half_width is radius_m for patches, width_m / 2 for cracks.
struct DefectSpec {
  DefectKind kind = DefectKind::kMoisture;
  std::size_t surface_index = 0;
  Eigen::Vector3d from_m = Eigen::Vector3d::Zero();  // centre for patches; line start for cracks / streaks
  Eigen::Vector3d to_m = Eigen::Vector3d::Zero();    // == from_m for round patches
  double half_width_m = 0.5;
  double edge_softness_m = 0.1;
  // moisture, crack: signed change in degC (wet and cracked concrete is usually colder: negative).
  // delamination: the contrast at the warmest time of the day (positive); it scales with the heat flow.
  double delta_t_c = -1.0;
  // Only points whose surface normal is within 60 deg of this apply (the face the defect is on); zero: any.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
};

// Where the sun is (partly) blocked without geometry to cast the shadow: an axis-aligned world box, active
// between two times of day.
struct ShadeRegion {
  std::string name;
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
  double from_h = 0.0;  // active for from_h <= t < to_h (wrapping past midnight when from_h > to_h)
  double to_h = 24.0;
  double sun_fraction = 0.0;  // fraction of the direct sun still arriving (0 full shade, 0.3 dappled)
  // The shade sets in and lifts linearly over this long at both ends (a shadow edge sweeping across), so the
  // temperature never jumps in time; 0: at once.
  double fade_h = 0.0;
};

struct SceneDescription {
  std::string file;  // where it came from (for messages)
  std::string name;
  SiteLocation location;
  DiurnalCurve ambient_temperature_c{28.0};
  // Effective radiometric temperature of the sky, what a ray hitting nothing sees (clear summer skies are
  // 10-20 degC colder than the air).
  DiurnalCurve sky_temperature_c{15.0};
  std::vector<Material> materials;
  std::vector<SurfaceSpec> surfaces;
  std::vector<DefectSpec> defects;
  std::vector<ShadeRegion> shade_regions;
};

}  // namespace thermolio::sim
