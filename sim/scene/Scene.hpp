#pragma once
// A loaded scene: the validated description plus every surface's world-frame triangles, indexed by surface
// id (the position in the file's `surfaces` list). Immutable once built; RayCaster and TemperatureField
// hold references to it, so keep it alive as long as they are.
//
//   const thermolio::sim::Scene scene = thermolio::sim::Scene::load("sim/scenes/overpass.yaml");
//   const thermolio::sim::RayCaster caster(scene);
//   const thermolio::sim::TemperatureField field(scene, caster);
#include <optional>
#include <string>
#include <vector>

#include "sim/scene/SceneDescription.hpp"
#include "sim/scene/TriangleMesh.hpp"

namespace thermolio::sim {

class Scene {
 public:
  // A defect's centre or end points must be this close to its surface's triangles.
  static constexpr float kDefectSurfaceTolerance_m = 0.05f;

  // Throws SceneError (file, key) for any problem with the file or its meshes, or a defect off its surface.
  static Scene load(const std::string& path);
  explicit Scene(SceneDescription description);

  const SceneDescription& description() const { return description_; }
  const std::string& name() const { return description_.name; }
  std::size_t surface_count() const { return meshes_.size(); }
  const SurfaceSpec& surface(std::size_t id) const { return description_.surfaces.at(id); }
  const TriangleMesh& mesh(std::size_t id) const { return meshes_.at(id); }
  const Material& material_of(std::size_t surface_id) const {
    return description_.materials[description_.surfaces.at(surface_id).material_index];
  }
  std::optional<std::size_t> surface_id(const std::string& name) const;
  std::size_t triangle_count() const;
  // Axis-aligned bounds of all triangles.
  Eigen::Vector3f bounds_min() const { return bounds_min_; }
  Eigen::Vector3f bounds_max() const { return bounds_max_; }

 private:
  void check_defects_on_surfaces() const;

  SceneDescription description_;
  std::vector<TriangleMesh> meshes_;
  Eigen::Vector3f bounds_min_, bounds_max_;
};

}  // namespace thermolio::sim
