#include "sim/scene/TemperatureField.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace thermolio::sim {
namespace {

float smoothstep(float e0, float e1, float x) {
  if (x <= e0) return 0.0f;
  if (x >= e1) return 1.0f;
  const float t = (x - e0) / (e1 - e0);
  return t * t * (3.0f - 2.0f * t);
}

// How strongly a shade region acts at time t (0 .. 1): 1 inside [from, to), ramping over fade_h at both
// ends, wrapping past midnight when from > to.
double shade_weight(double t, const ShadeRegion& r) {
  auto wrap = [](double h) { return std::fmod(std::fmod(h, 24.0) + 24.0, 24.0); };
  const auto [from_h, to_h] = r.hours;
  const double duration = (to_h - from_h >= 24.0) ? 24.0 : wrap(to_h - from_h);
  const double since = wrap(t - from_h);
  if (since >= duration) return 0.0;
  if (r.fade_h <= 0.0 || duration >= 24.0) return 1.0;
  return std::clamp(std::min(since, duration - since) / r.fade_h, 0.0, 1.0);
}

// Cosine of 60 deg: a defect with a normal applies to faces turned at most this far from it.
constexpr float kDefectFaceCos = 0.5f;

}  // namespace

TemperatureField::TemperatureField(const Scene& scene, const RayCaster& caster, const TemperatureFieldConfig& config)
    : scene_(scene), caster_(caster), config_(config) {
  const SceneDescription& d = scene.description();
  for (std::size_t s = 0; s < d.surfaces.size(); ++s) {
    const Material& m = d.materials[d.surfaces[s].material_index];
    CompiledSurface cs{};
    cs.material = static_cast<std::uint32_t>(d.surfaces[s].material_index);
    cs.emissivity = static_cast<float>(m.emissivity);
    cs.reflectivity = static_cast<float>(m.reflectivity);
    cs.sun_response_c = static_cast<float>(m.sun_response_c);
    cs.specular = m.specular;
    cs.first_defect = static_cast<std::uint32_t>(defects_.size());
    for (const DefectSpec& spec : d.defects) {
      if (spec.surface_index != s) continue;
      CompiledDefect c{};
      c.kind = spec.kind;
      c.material = cs.material;
      c.from = spec.from_m.cast<float>();
      c.along = (spec.to_m - spec.from_m).cast<float>();
      const float len2 = c.along.squaredNorm();
      c.inv_len2 = len2 > 0.0f ? 1.0f / len2 : 0.0f;
      c.inner_m = static_cast<float>(spec.half_width_m - 0.5 * spec.edge_softness_m);
      c.outer_m = static_cast<float>(spec.half_width_m + 0.5 * spec.edge_softness_m);
      c.delta_t_c = static_cast<float>(spec.delta_t_c);
      c.normal = spec.normal.cast<float>();
      c.box_min = (spec.from_m.cwiseMin(spec.to_m).array() - (c.outer_m + 1e-4)).matrix().cast<float>();
      c.box_max = (spec.from_m.cwiseMax(spec.to_m).array() + (c.outer_m + 1e-4)).matrix().cast<float>();
      defects_.push_back(c);
    }
    cs.defect_count = static_cast<std::uint32_t>(defects_.size()) - cs.first_defect;
    surfaces_.push_back(cs);
  }
}

TemperatureField::Snapshot TemperatureField::at(double time_of_day_h) const {
  if (!std::isfinite(time_of_day_h)) throw std::invalid_argument("TemperatureField::at: time of day is not finite");
  const SceneDescription& d = scene_.description();
  Snapshot s;
  s.field_ = this;
  s.time_of_day_h_ = std::fmod(std::fmod(time_of_day_h, 24.0) + 24.0, 24.0);
  s.sun_ = solar_position(d.location, s.time_of_day_h_);
  s.sun_dir_ = s.sun_.direction_world.cast<float>();
  s.irradiance_ = static_cast<float>(s.sun_.relative_irradiance);
  s.ambient_c_ = d.ambient_temperature_c.at(s.time_of_day_h_);
  s.sky_c_ = d.sky_temperature_c.at(s.time_of_day_h_);
  for (const Material& m : d.materials) {
    const double v = m.temperature_c.at(s.time_of_day_h_);
    s.material_c_.push_back(static_cast<float>(v));
    const double mean = m.temperature_c.mean();
    const double up = m.temperature_c.maximum() - mean, down = mean - m.temperature_c.minimum();
    double f = 0.0;
    if (v > mean && up > 1e-9) f = (v - mean) / up;
    if (v < mean && down > 1e-9) f = (v - mean) / down;
    s.heat_flow_.push_back(static_cast<float>(std::clamp(f, -1.0, 1.0)));
  }
  for (const ShadeRegion& r : d.shade_regions) {
    const double w = shade_weight(s.time_of_day_h_, r);
    if (w > 0.0)
      s.shades_.push_back({r.min_m.cast<float>(), r.max_m.cast<float>(),
                           static_cast<float>(1.0 - w * (1.0 - r.sun_fraction))});
  }
  return s;
}

SurfaceSample TemperatureField::sample(std::size_t surface_id, const Eigen::Vector3f& point_world,
                                       const Eigen::Vector3f& normal_world, double time_of_day_h) const {
  return at(time_of_day_h).sample(surface_id, point_world, normal_world);
}

std::optional<TruthSample> TemperatureField::true_temperature(const Eigen::Vector3f& point_world,
                                                              double time_of_day_h, float tolerance_m) const {
  const std::optional<ClosestSurfacePoint> c = caster_.closest_point(point_world, tolerance_m);
  if (!c) return std::nullopt;
  TruthSample t;
  t.where = *c;
  t.sample = at(time_of_day_h).sample(static_cast<std::size_t>(c->surface_id), c->point, c->normal);
  return t;
}

float TemperatureField::Snapshot::shade_fraction(const Eigen::Vector3f& p) const {
  float f = 1.0f;
  for (const ActiveShade& s : shades_)
    if ((p.array() >= s.min.array()).all() && (p.array() <= s.max.array()).all()) f = std::min(f, s.sun_fraction);
  return f;
}

// Inlined into the batch loop: the call's own cost (saving and restoring registers) was a quarter of this
// function's time (perf), paid ~150 000 times a frame.
[[gnu::always_inline]] inline void TemperatureField::Snapshot::unshadowed(std::size_t surface_id,
                                                                          const Eigen::Vector3f& p,
                                                                          const Eigen::Vector3f& n,
                                                                          SurfaceSample& out,
                                                                          float& sun_term_c) const {
  const TemperatureField& f = *field_;
  if (surface_id >= f.surfaces_.size())
    throw std::out_of_range("TemperatureField: surface id " + std::to_string(surface_id) + " is not in scene '" +
                            f.scene_.name() + "'");
  const CompiledSurface& cs = f.surfaces_[surface_id];
  out = SurfaceSample{};
  out.surface_id = static_cast<std::int32_t>(surface_id);
  out.emissivity = cs.emissivity;
  out.reflectivity = cs.reflectivity;
  out.specular = cs.specular;
  float t = material_c_[cs.material];
  for (std::uint32_t i = 0; i < cs.defect_count; ++i) {
    const CompiledDefect& d = f.defects_[cs.first_defect + i];
    if ((p.array() < d.box_min.array()).any() || (p.array() > d.box_max.array()).any()) continue;
    if (d.normal.x() != 0.0f || d.normal.y() != 0.0f || d.normal.z() != 0.0f)
      if (n.dot(d.normal) < kDefectFaceCos) continue;
    const Eigen::Vector3f ap = p - d.from;
    const float s = std::clamp(ap.dot(d.along) * d.inv_len2, 0.0f, 1.0f);
    const float dist2 = (ap - s * d.along).squaredNorm();
    if (dist2 >= d.outer_m * d.outer_m) continue;
    const float w = 1.0f - smoothstep(d.inner_m, d.outer_m, std::sqrt(dist2));
    const float scale = d.kind == DefectKind::kDelamination ? heat_flow_[d.material] : 1.0f;
    t += d.delta_t_c * scale * w;
  }
  out.temperature_c = t;
  sun_term_c = 0.0f;
  out.sun_fraction = 0.0f;
  const float cos_incidence = n.dot(sun_dir_);
  if (irradiance_ > 0.0f && cos_incidence > 0.0f && cs.sun_response_c > 0.0f) {
    const float lit = shade_fraction(p);
    out.sun_fraction = lit;
    sun_term_c = cs.sun_response_c * irradiance_ * cos_incidence * lit;
  }
}

SurfaceSample TemperatureField::Snapshot::sample(std::size_t surface_id, const Eigen::Vector3f& point_world,
                                                 const Eigen::Vector3f& normal_world) const {
  float sun_term_c = 0.0f;
  SurfaceSample out;
  unshadowed(surface_id, point_world, normal_world, out, sun_term_c);
  if (sun_term_c > 0.0f && field_->config_.ray_cast_shadows) {
    const Ray r{point_world + field_->config_.shadow_ray_offset_m * normal_world, sun_dir_};
    if (field_->caster_.occluded(r, std::numeric_limits<float>::infinity(), true)) {
      sun_term_c = 0.0f;
      out.sun_fraction = 0.0f;
    }
  }
  out.temperature_c += sun_term_c;
  return out;
}

SurfaceSample TemperatureField::Snapshot::sample(const RayHit& hit) const {
  if (!hit.hit()) {
    SurfaceSample sky;
    sky.temperature_c = static_cast<float>(sky_c_);
    sky.emissivity = 1.0f;
    return sky;
  }
  return sample(static_cast<std::size_t>(hit.surface_id), hit.point, hit.normal);
}

void TemperatureField::Snapshot::sample(std::span<const RayHit> hits, std::span<SurfaceSample> out) const {
  if (hits.size() != out.size()) throw std::invalid_argument("Snapshot::sample: hits and out differ in size");
  constexpr std::size_t kChunk = 256;
  Ray rays[kChunk];
  std::uint8_t blocked[kChunk];
  std::uint32_t index[kChunk];
  float sun_c[kChunk];
  const bool shadows = field_->config_.ray_cast_shadows;
  for (std::size_t begin = 0; begin < hits.size(); begin += kChunk) {
    const std::size_t n = std::min(kChunk, hits.size() - begin);
    std::size_t pending = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const RayHit& h = hits[begin + k];
      SurfaceSample& o = out[begin + k];
      if (!h.hit()) {
        o = SurfaceSample{};
        o.temperature_c = static_cast<float>(sky_c_);
        continue;
      }
      float sun_term_c = 0.0f;
      unshadowed(static_cast<std::size_t>(h.surface_id), h.point, h.normal, o, sun_term_c);
      if (sun_term_c > 0.0f && shadows) {
        rays[pending] = {h.point + field_->config_.shadow_ray_offset_m * h.normal, sun_dir_};
        index[pending] = static_cast<std::uint32_t>(begin + k);
        sun_c[pending] = sun_term_c;
        ++pending;
      } else {
        o.temperature_c += sun_term_c;
      }
    }
    if (pending == 0) continue;
    field_->caster_.occluded(std::span<const Ray>(rays, pending), std::span<std::uint8_t>(blocked, pending),
                             std::numeric_limits<float>::infinity(), true);
    for (std::size_t k = 0; k < pending; ++k) {
      SurfaceSample& o = out[index[k]];
      if (blocked[k])
        o.sun_fraction = 0.0f;
      else
        o.temperature_c += sun_c[k];
    }
  }
}

}  // namespace thermolio::sim
