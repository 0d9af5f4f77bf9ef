#pragma once
// What the imager is told a pixel sees, from what its ray hit (ThermalRenderer, EdgeSupersampler and the
// realtime bench's breakdown share it): a miss sees the sky; a hit is a grey surface at its temperature and
// emissivity that reflects the sky when it faces up and the air otherwise, except a specular one (glass,
// polished metal), which mirrors what its reflected ray hits (or the sky).
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "sim/scene/RayCaster.hpp"
#include "sim/scene/TemperatureField.hpp"
#include "sim/thermal/ThermalImager.hpp"

namespace thermolio::sim {

// Buffers of the mirror rays, kept between frames so a frame allocates nothing.
struct MirrorScratch {
  std::vector<std::size_t> pixels;
  std::vector<Ray> rays;
  std::vector<RayHit> hits;
  std::vector<SurfaceSample> samples;
};

// scene[i] from directions[i] (world), hits[i] and samples[i] (the field's sample of hits[i]); all spans of
// one size. Returns the number of mirror rays cast.
std::size_t assemble_scene_samples(const RayCaster& caster, const TemperatureField::Snapshot& now,
                                   std::span<const Eigen::Vector3f> directions, std::span<const RayHit> hits,
                                   std::span<const SurfaceSample> samples, float max_distance_m,
                                   std::span<SceneSample> scene, MirrorScratch& scratch);

}  // namespace thermolio::sim
