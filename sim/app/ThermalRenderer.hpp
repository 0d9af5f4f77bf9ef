#pragma once
// One thermal frame of a simulated run: the camera's pixel rays (through the simulated lens's distortion)
// from its pose at the frame's instant, ray cast into the scene; each hit's true temperature, emissivity and
// what it reflects go through the imager (Planck with the camera's true spectral response, NETD noise) to
// DN. Misses see the sky.
//
// Reflected temperature, the (1 - emissivity) part of a surface's radiance: a specular surface (glass,
// polished metal) mirrors what its reflected ray hits (or the sky); a diffuse one reflects the sky when it
// faces up and the surrounding air temperature otherwise (a grey-world approximation; SceneSampleAssembly).
// Pixels on an edge between surfaces integrate their area (EdgeSupersampler), as a detector pixel does.
//
// Not thread-safe (scratch buffers, the imager's noise stream): one renderer per camera thread.
#include <cstdint>
#include <span>
#include <vector>

#include "sim/app/EdgeSupersampler.hpp"
#include "sim/app/SceneSampleAssembly.hpp"
#include "sim/app/SimulatedWorld.hpp"
#include "sim/thermal/PixelRays.hpp"
#include "sim/thermal/ThermalImager.hpp"

namespace thermolio::sim {

class ThermalRenderer {
 public:
  // The imager's size must match the rig's intrinsics.
  ThermalRenderer(const SimulatedWorld& world, const ThermalImagerConfig& imager,
                  const EdgeSupersamplerConfig& edges = {});
  // The supersampler refers to this object's pixel rays and imager table.
  ThermalRenderer(const ThermalRenderer&) = delete;
  ThermalRenderer& operator=(const ThermalRenderer&) = delete;
  // The frame at run time t_s (its pose, the time of day then). pixels.size() must be width x height.
  void render(double t_s, std::span<std::uint16_t> pixels);

  const ThermalImager& imager() const { return imager_; }
  int width_px() const { return rays_.width_px(); }
  int height_px() const { return rays_.height_px(); }
  // Pixels the last render() integrated over their area (edges between surfaces).
  std::size_t last_edge_pixels() const { return last_edge_pixels_; }

 private:
  const SimulatedWorld& world_;
  PixelRays rays_;
  ThermalImager imager_;
  float max_distance_m_ = 1000.0f;
  std::vector<Eigen::Vector3f> directions_world_;
  std::vector<RayHit> hits_;
  std::vector<SurfaceSample> samples_;
  std::vector<SceneSample> scene_;
  MirrorScratch mirrors_;
  EdgeSupersampler edges_;
  std::size_t last_edge_pixels_ = 0;
};

}  // namespace thermolio::sim
