#include "sim/app/SceneSampleAssembly.hpp"

namespace thermolio::sim {

std::size_t assemble_scene_samples(const RayCaster& caster, const TemperatureField::Snapshot& now,
                                   std::span<const Eigen::Vector3f> directions, std::span<const RayHit> hits,
                                   std::span<const SurfaceSample> samples, float max_distance_m,
                                   std::span<SceneSample> scene, MirrorScratch& scratch) {
  const double sky_c = now.sky_temperature_c();
  const double air_c = now.ambient_temperature_c();
  scratch.pixels.clear();
  scratch.rays.clear();
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const SurfaceSample& s = samples[i];
    if (!hits[i].hit()) {
      scene[i] = SceneSample::sky(sky_c);
      continue;
    }
    const Eigen::Vector3f& n = hits[i].normal;
    scene[i] = {s.temperature_c, s.emissivity, n.z() > 0.5f ? sky_c : air_c};
    if (s.specular && s.emissivity < 1.0f) {
      const Eigen::Vector3f& d = directions[i];
      scratch.pixels.push_back(i);
      scratch.rays.push_back({hits[i].point, (d - 2.0f * d.dot(n) * n).normalized()});
    }
  }
  if (scratch.rays.empty()) return 0;
  scratch.hits.resize(scratch.rays.size());
  scratch.samples.resize(scratch.rays.size());
  caster.intersect(scratch.rays, scratch.hits, max_distance_m);
  now.sample(scratch.hits, scratch.samples);
  for (std::size_t k = 0; k < scratch.pixels.size(); ++k) {
    scene[scratch.pixels[k]].reflected_temperature_c =
        scratch.hits[k].hit() ? double(scratch.samples[k].temperature_c) : sky_c;
  }
  return scratch.rays.size();
}

}  // namespace thermolio::sim
