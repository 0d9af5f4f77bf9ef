#include "sim/app/ThermalRenderer.hpp"

#include <stdexcept>
#include <string>

namespace thermolio::sim {

ThermalRenderer::ThermalRenderer(const SimulatedWorld& world, const ThermalImagerConfig& imager)
    : world_(world), rays_(camera::PinholeCamera(world.rig().camera.intrinsics)), imager_(imager) {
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
  const auto& rays = rays_.rays();
  for (std::size_t i = 0; i < rays.size(); ++i) directions_world_[i] = R * rays[i];
  world_.caster().intersect(origin, directions_world_, hits_, max_distance_m_);
  const TemperatureField::Snapshot now = world_.field().at(world_.time_of_day_h(t_s));
  now.sample(hits_, samples_);
  const double sky_c = now.sky_temperature_c();
  const double air_c = now.ambient_temperature_c();

  mirror_pixels_.clear();
  mirror_rays_.clear();
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const SurfaceSample& s = samples_[i];
    if (!hits_[i].hit()) {
      scene_[i] = SceneSample::sky(sky_c);
      continue;
    }
    const Eigen::Vector3f& n = hits_[i].normal;
    scene_[i] = {s.temperature_c, s.emissivity, n.z() > 0.5f ? sky_c : air_c};
    if (s.specular && s.emissivity < 1.0f) {
      const Eigen::Vector3f& d = directions_world_[i];
      mirror_pixels_.push_back(i);
      mirror_rays_.push_back({hits_[i].point, (d - 2.0f * d.dot(n) * n).normalized()});
    }
  }
  if (!mirror_rays_.empty()) {
    mirror_hits_.resize(mirror_rays_.size());
    mirror_samples_.resize(mirror_rays_.size());
    world_.caster().intersect(mirror_rays_, mirror_hits_, max_distance_m_);
    now.sample(mirror_hits_, mirror_samples_);
    for (std::size_t k = 0; k < mirror_pixels_.size(); ++k) {
      scene_[mirror_pixels_[k]].reflected_temperature_c =
          mirror_hits_[k].hit() ? double(mirror_samples_[k].temperature_c) : sky_c;
    }
  }
  imager_.render(scene_, t_s, pixels);
}

}  // namespace thermolio::sim
