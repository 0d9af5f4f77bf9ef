#pragma once
// The true temperature of every surface point at any time of day, with what the sensors need beside it
// (emissivity, LiDAR reflectivity). T(x, t) is built from
//   material curve T_m(t)                                   shaded surface over the day
// + sun_response_c * irradiance(t) * max(0, n . s(t)) * lit(x, t)   direct sun: s from the solar position,
//                                                           lit = 0 in a ray-cast shadow, shade regions scale it
// + sum of defects on the surface, each delta_t_c * weight(distance to its centre / line)
//   (delamination: delta_t_c * heat_flow_m(t), heat_flow = +1 at the material's warmest time, -1 at its
//   coldest, 0 when the surface passes its daily mean: warm by day, cold at night, no contrast at dawn and
//   dusk - the heat-flow reversal FACTS.md describes).
//
// Everything that depends only on the time (sun direction, curve values, which shade regions are active) is
// computed once in a Snapshot; Snapshot::sample is then a few multiplications per defect plus, for sunlit
// faces only, one shadow ray. Use one Snapshot per camera frame / LiDAR packet:
//
//   TemperatureField field(scene, caster);
//   const TemperatureField::Snapshot now = field.at(12.75);          // 12:45
//   caster.intersect(origin, dirs, hits, 200.0f);
//   now.sample(hits, samples);                                       // batch: shadow rays in packets
//   // samples[i].temperature_c, .emissivity, .reflectivity; misses get the sky (now.sky_temperature_c())
//
//   auto truth = field.true_temperature(point_world, 22.17, 0.05f);  // ground truth at any world point
//
// A Snapshot points at its field (keep the field alive); it is immutable, so threads may share one.
// Cost (bench_sim_raycast, overpass, one thread): a 640x512 frame of rays plus temperatures runs at 34 M
// rays/s at 12:45 (shadow rays for the sunlit fifth of the pixels) and 41 M at night, against 59 M for the
// rays alone - so shadows are not cached; ray_cast_shadows = false leaves only the shade regions. Nor are
// they skipped where provably lit: an exact grid on the plane normal to the sun (issue 11.7) ruled out 2/3
// of the overpass walk's shadow rays, but those are the unoccluded ones Embree answers quickly, and filling
// and asking the grid cost ~1 ms a frame more than it saved.
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sim/scene/RayCaster.hpp"
#include "sim/scene/Scene.hpp"
#include "sim/scene/SolarPosition.hpp"

namespace thermolio::sim {

// Floats: 24 bytes a sample, so a frame's worth streams through the cache (float resolution at 30 degC is
// 2 uK, far under any camera's NETD).
struct SurfaceSample {
  float temperature_c = 0.0f;  // true surface temperature
  float emissivity = 1.0f;     // 8-14 um
  float reflectivity = 0.0f;   // LiDAR diffuse reflectance 0..1
  // Direct sun reaching the point, 0 (shadow) .. 1, before the cos factor. Only evaluated where the sun could
  // heat the point (sun up, face turned to it, material with a sun response); 0 everywhere else.
  float sun_fraction = 0.0f;
  std::int32_t surface_id = kNoSurface;
  bool specular = false;  // glass / polished metal: mirror-like reflection
};

struct TemperatureFieldConfig {
  // Shadows from the scene's geometry by a ray towards the sun; false: shade regions only (cheaper).
  bool ray_cast_shadows = true;
  // Shadow rays start this far off the surface along its normal (above float noise at 100 m).
  float shadow_ray_offset_m = 2.0e-3f;
};

struct TruthSample {
  SurfaceSample sample;
  ClosestSurfacePoint where;  // the surface point whose temperature this is
};

class TemperatureField {
 public:
  class Snapshot;

  TemperatureField(const Scene& scene, const RayCaster& caster, const TemperatureFieldConfig& config = {});

  // All time-dependent state at a time of day (hours, any finite value; wraps modulo 24). Throws
  // std::invalid_argument when the time is not finite.
  Snapshot at(double time_of_day_h) const;

  // One point of a known surface (e.g. from a RayHit, or a mesh vertex). normal_world is the outward normal.
  SurfaceSample sample(std::size_t surface_id, const Eigen::Vector3f& point_world,
                       const Eigen::Vector3f& normal_world, double time_of_day_h) const;

  // Ground truth for any world point: the nearest surface point within tolerance_m, its temperature then;
  // nullopt when no surface is that close.
  std::optional<TruthSample> true_temperature(const Eigen::Vector3f& point_world, double time_of_day_h,
                                              float tolerance_m = 0.05f) const;

  const Scene& scene() const { return scene_; }
  const RayCaster& caster() const { return caster_; }

 private:
  // Per-surface data resolved once (material values, the defects that lie on it).
  struct CompiledDefect {
    DefectKind kind;
    std::uint32_t material;  // of its surface, for the heat-flow factor
    Eigen::Vector3f from, along;  // segment from + s * along, s in [0, 1]
    float inv_len2;               // 1 / |along|^2 (0 for a round patch)
    float inner_m, outer_m;       // weight 1 inside inner, 0 beyond outer
    float delta_t_c;
    Eigen::Vector3f normal;  // zero: any face
    Eigen::Vector3f box_min, box_max;  // where the weight can be non-zero (cheap early out)
  };
  struct CompiledSurface {
    std::uint32_t material;
    float emissivity, reflectivity, sun_response_c;
    bool specular;
    std::uint32_t first_defect, defect_count;  // range in defects_
  };

  const Scene& scene_;
  const RayCaster& caster_;
  TemperatureFieldConfig config_;
  std::vector<CompiledSurface> surfaces_;
  std::vector<CompiledDefect> defects_;  // grouped by surface
};

class TemperatureField::Snapshot {
 public:
  double time_of_day_h() const { return time_of_day_h_; }
  const SunPosition& sun() const { return sun_; }
  double ambient_temperature_c() const { return ambient_c_; }
  // What a ray that hits nothing sees.
  double sky_temperature_c() const { return sky_c_; }

  // Throws std::out_of_range for a surface id the scene does not have.
  SurfaceSample sample(std::size_t surface_id, const Eigen::Vector3f& point_world,
                       const Eigen::Vector3f& normal_world) const;
  // A miss gives surface_id kNoSurface, the sky temperature and emissivity 1.
  SurfaceSample sample(const RayHit& hit) const;
  // Batch: the shadow rays of the batch go to Embree in 16-ray packets. Sizes must match.
  void sample(std::span<const RayHit> hits, std::span<SurfaceSample> out) const;

  // The heat-flow factor of a material at this time (-1 .. 1), what delamination contrast scales with.
  double heat_flow(std::size_t material_index) const { return heat_flow_.at(material_index); }
  // The shaded temperature of a material now (its curve).
  double material_temperature_c(std::size_t material_index) const { return material_c_.at(material_index); }

 private:
  friend class TemperatureField;
  // Everything but the ray-cast shadow, into out; sun_term_c > 0 when the sun would heat the point. Fills
  // the caller's sample in place: returned by value, the batch's copy of it stalled on a store-forward
  // (a third of the batch's own time, perf).
  void unshadowed(std::size_t surface_id, const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                  SurfaceSample& out, float& sun_term_c) const;
  float shade_fraction(const Eigen::Vector3f& p) const;

  const TemperatureField* field_ = nullptr;
  double time_of_day_h_ = 0.0;
  SunPosition sun_;
  Eigen::Vector3f sun_dir_ = Eigen::Vector3f::UnitZ();
  float irradiance_ = 0.0f;
  double ambient_c_ = 0.0, sky_c_ = 0.0;
  std::vector<float> material_c_;
  std::vector<float> heat_flow_;
  struct ActiveShade {
    Eigen::Vector3f min, max;
    float sun_fraction;
  };
  std::vector<ActiveShade> shades_;
};

}  // namespace thermolio::sim
