#include "sim/scene/Scene.hpp"

#include <limits>

#include "sim/scene/SceneLoader.hpp"

namespace thermolio::sim {

Scene Scene::load(const std::string& path) { return Scene(load_scene_description(path)); }

Scene::Scene(SceneDescription description) : description_(std::move(description)) {
  bounds_min_ = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  bounds_max_ = Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest());
  for (std::size_t i = 0; i < description_.surfaces.size(); ++i) {
    meshes_.push_back(build_surface_mesh(description_.surfaces[i], description_.file, i));
    for (const Eigen::Vector3f& v : meshes_.back().vertices) {
      bounds_min_ = bounds_min_.cwiseMin(v);
      bounds_max_ = bounds_max_.cwiseMax(v);
    }
  }
}

std::optional<std::size_t> Scene::surface_id(const std::string& name) const {
  for (std::size_t i = 0; i < description_.surfaces.size(); ++i)
    if (description_.surfaces[i].name == name) return i;
  return std::nullopt;
}

std::size_t Scene::triangle_count() const {
  std::size_t n = 0;
  for (const TriangleMesh& m : meshes_) n += m.triangles.size();
  return n;
}

}  // namespace thermolio::sim
