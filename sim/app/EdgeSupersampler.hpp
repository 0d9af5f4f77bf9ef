#pragma once
// A real detector pixel integrates the radiance over its area (and the lens blurs a little more); one ray
// through the pixel centre does not: a step edge then lands in whichever pixel holds the centre, so a long
// edge nearly parallel to the pixel rows is off by the same fraction of a pixel all along, and a calibration
// that locates edges to sub-pixel precision (paper §3.3) inherits that as a bias (~0.5 px, 0.08 deg on the
// simulated calibration scene). So pixels whose neighbourhood is not one smooth surface — a neighbour sees
// another surface or the sky, a face at another angle or a surface much farther away — and whose neighbour
// also looks different (another temperature, emissivity or reflection: an edge without contrast needs no
// integration) are integrated with
// four rotated-grid sub-pixel rays (offsets +-1/8, +-3/8 px on both axes, so a near-horizontal or
// near-vertical edge is located to 1/8 px), their observed radiances averaged and handed to the imager as
// the blackbody temperature of that mean radiance. The rest of the image (smooth surfaces, the sky, defects
// with soft edges) keeps its single centre ray: integrating those would change nothing but the cost.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

#include "common/config/Key.hpp"
#include "common/radiometry/BandRadianceTable.hpp"
#include "sim/app/SceneSampleAssembly.hpp"
#include "sim/thermal/PixelRays.hpp"

namespace thermolio::sim {

struct EdgeSupersamplerConfig {
  bool enabled = config::key(&enabled, "enabled", true,
                             "Integrate the pixels on edges between surfaces with four sub-pixel rays");
  // Neighbours whose normals differ by more than this angle are different faces.
  double face_angle_deg = config::key(
      &face_angle_deg, "face_angle_deg", 25.0,
      {"> 0 and < 180", [](const double& deg) { return deg > 0.0 && deg < 180.0; }},
      "Neighbours whose surface normals differ by more than this angle are different faces, degrees");
  // Neighbours on the same face whose hit distances differ by more than this fraction of the nearer one
  // are a depth step (a surface folding behind itself).
  double depth_step_fraction =
      config::key(&depth_step_fraction, "depth_step_fraction", 0.05, config::positive,
                  "Neighbours whose hit distances differ by more than this fraction of the nearer one are a "
                  "depth step");
  // ... and only where the two centre rays see temperatures (object or reflected) this far apart, or
  // different emissivities.
  double min_contrast_k = config::key(&min_contrast_k, "min_contrast_k", 0.05, config::non_negative,
                                      "Only edges whose two sides differ by this much (object or reflected "
                                      "temperature, kelvin) or in emissivity are integrated");
};

class EdgeSupersampler {
 public:
  // `table`: the camera's TRUE L(T) (the imager's), to average radiance rather than temperature.
  EdgeSupersampler(const PixelRays& rays, const radiometry::BandRadianceTable& table,
                   const EdgeSupersamplerConfig& config = {});

  // Replaces scene[i] of every edge pixel (found from hits and scene: the centre rays' of this frame) by its
  // area integral. R_world_cam and origin_world are the frame's camera pose. Returns the number of pixels
  // integrated.
  std::size_t apply(const RayCaster& caster, const TemperatureField::Snapshot& now,
                    const Eigen::Matrix3f& R_world_cam, const Eigen::Vector3f& origin_world,
                    std::span<const RayHit> hits, float max_distance_m, std::span<SceneSample> scene);

  static constexpr int kSubsamples = 4;

 private:
  // Direction of the ray through (u + du, v + dv), camera frame: bilinear in the pixel-centre rays
  // (distortion is smooth at this scale), normalised.
  Eigen::Vector3f subpixel_ray(int u, int v, float du, float dv) const;

  const PixelRays& rays_;
  const radiometry::BandRadianceTable& table_;
  EdgeSupersamplerConfig config_;
  float min_normal_dot_;
  std::vector<unsigned char> edge_;
  std::vector<std::size_t> pixels_;
  std::vector<Eigen::Vector3f> directions_;
  std::vector<RayHit> hits_;
  std::vector<SurfaceSample> samples_;
  std::vector<SceneSample> scene_;
  MirrorScratch mirrors_;
};

}  // namespace thermolio::sim
