#include "sim/app/ThermalRenderer.hpp"

#include <stdexcept>
#include <string>

namespace thermolio::sim {

ThermalRenderer::ThermalRenderer(const SimulatedWorld& world, const ThermalImagerConfig& imager,
                                 const EdgeSupersamplerConfig& edges)
    : world_(world),
      rays_(camera::PinholeCamera(world.rig().camera.intrinsics)),
      imager_(imager),
      edges_(rays_, imager_.truth_model().table(), edges) {
  if (imager.width_px != rays_.width_px() || imager.height_px != rays_.height_px()) {
    throw std::invalid_argument("thermal imager is " + std::to_string(imager.width_px) + "x" +
                                std::to_string(imager.height_px) + " but the rig's camera is " +
                                std::to_string(rays_.width_px()) + "x" + std::to_string(rays_.height_px()));
  }
  const std::size_t n = rays_.rays().size();
  directions_world_.resize(n);
  hits_.resize(n);
  samples_.resize(n);
  scene_.resize(n);
}

void ThermalRenderer::render(double t_s, std::span<std::uint16_t> pixels) {
  const Eigen::Isometry3d pose = world_.T_world_cam(t_s);
  const Eigen::Matrix3f R = pose.rotation().cast<float>();
  const Eigen::Vector3f origin = pose.translation().cast<float>();
  world_.caster().intersect(origin, R, rays_.rays(), directions_world_, hits_, max_distance_m_);
  const TemperatureField::Snapshot now = world_.field().at(world_.time_of_day_h(t_s));
  now.sample(hits_, samples_);
  assemble_scene_samples(world_.caster(), now, directions_world_, hits_, samples_, max_distance_m_, scene_,
                         mirrors_);
  last_edge_pixels_ = edges_.apply(world_.caster(), now, R, origin, hits_, max_distance_m_, scene_);
  imager_.render(scene_, t_s, pixels);
}

}  // namespace thermolio::sim
