#include "sim/scene/Scene.hpp"

#include <cstdio>
#include <limits>

#include "sim/scene/SceneError.hpp"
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
  check_defects_on_surfaces();
}

namespace {
std::string format_point(const Eigen::Vector3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "[%g, %g, %g]", p.x(), p.y(), p.z());
  return buf;
}
}  // namespace

void Scene::check_defects_on_surfaces() const {
  for (std::size_t i = 0; i < description_.defects.size(); ++i) {
    const DefectSpec& d = description_.defects[i];
    const TriangleMesh& mesh = meshes_[d.surface_index];
    for (const Eigen::Vector3d& p : {d.from_m, d.to_m}) {
      const float dist = distance_to_mesh(mesh, p.cast<float>());
      if (dist > kDefectSurfaceTolerance_m) {
        char buf[128];
        std::snprintf(buf, sizeof buf, " is %.3f m from surface '%s'; a defect must lie on its surface (within %.2f m)",
                      dist, description_.surfaces[d.surface_index].name.c_str(), kDefectSurfaceTolerance_m);
        throw SceneError(description_.file, "defects[" + std::to_string(i) + "]", "point " + format_point(p) + buf);
      }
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
