#include "sim/app/EdgeSupersampler.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace thermolio::sim {
namespace {

// Rotated-grid offsets (px): every sub-ray has its own column and its own row, a quarter pixel apart.
constexpr float kOffsets[EdgeSupersampler::kSubsamples][2] = {
    {0.125f, -0.375f}, {0.375f, 0.125f}, {-0.125f, 0.375f}, {-0.375f, -0.125f}};

}  // namespace

EdgeSupersampler::EdgeSupersampler(const PixelRays& rays, const radiometry::BandRadianceTable& table,
                                   const EdgeSupersamplerConfig& config)
    : rays_(rays), table_(table), config_(config) {
  config::validate_keys(config, "EdgeSupersamplerConfig");
  if (rays.width_px() < 2 || rays.height_px() < 2)
    throw std::invalid_argument("EdgeSupersampler needs an image of at least 2 x 2 pixels");
  min_normal_dot_ = static_cast<float>(std::cos(config.face_angle_deg * std::numbers::pi / 180.0));
  edge_.resize(rays.rays().size());
}

Eigen::Vector3f EdgeSupersampler::subpixel_ray(int u, int v, float du, float dv) const {
  // The cell of four pixel centres that holds (u + du, v + dv), clamped to the image (so the border pixels
  // extrapolate linearly from their inner neighbours).
  const int u0 = std::clamp(du >= 0.0f ? u : u - 1, 0, rays_.width_px() - 2);
  const int v0 = std::clamp(dv >= 0.0f ? v : v - 1, 0, rays_.height_px() - 2);
  const float a = float(u - u0) + du, b = float(v - v0) + dv;
  const Eigen::Vector3f top = (1.0f - a) * rays_.at(u0, v0) + a * rays_.at(u0 + 1, v0);
  const Eigen::Vector3f bottom = (1.0f - a) * rays_.at(u0, v0 + 1) + a * rays_.at(u0 + 1, v0 + 1);
  return ((1.0f - b) * top + b * bottom).normalized();
}

std::size_t EdgeSupersampler::apply(const RayCaster& caster, const TemperatureField::Snapshot& now,
                                    const Eigen::Matrix3f& R_world_cam, const Eigen::Vector3f& origin_world,
                                    std::span<const RayHit> hits, float max_distance_m,
                                    std::span<SceneSample> scene) {
  if (!config_.enabled) return 0;
  const int w = rays_.width_px(), h = rays_.height_px();
  if (hits.size() != edge_.size() || scene.size() != edge_.size())
    throw std::invalid_argument("EdgeSupersampler::apply: hits and scene must have one entry per pixel");
  const float depth_step = static_cast<float>(config_.depth_step_fraction);
  const double contrast_k = config_.min_contrast_k;
  const auto looks_different = [&](const SceneSample& a, const SceneSample& b) {
    return std::abs(a.object_temperature_c - b.object_temperature_c) > contrast_k ||
           a.emissivity != b.emissivity ||
           (a.emissivity < 1.0 && std::abs(a.reflected_temperature_c - b.reflected_temperature_c) > contrast_k);
  };
  const auto geometry_steps = [&](const RayHit& a, const RayHit& b) {
    if (a.hit() != b.hit()) return true;
    if (!a.hit()) return false;  // sky beside sky
    if (a.surface_id != b.surface_id || a.normal.dot(b.normal) < min_normal_dot_) return true;
    return std::abs(a.distance_m - b.distance_m) > depth_step * std::min(a.distance_m, b.distance_m);
  };
  const auto differ = [&](std::size_t i, std::size_t j) {
    return looks_different(scene[i], scene[j]) && geometry_steps(hits[i], hits[j]);
  };
  // An edge lies somewhere between two differing pixel centres, i.e. in either pixel: mark both.
  std::fill(edge_.begin(), edge_.end(), 0);
  for (int v = 0; v < h; ++v) {
    const std::size_t row = std::size_t(v) * std::size_t(w);
    for (int u = 0; u < w; ++u) {
      const std::size_t i = row + std::size_t(u);
      if (u + 1 < w && differ(i, i + 1)) edge_[i] = edge_[i + 1] = 1;
      if (v + 1 < h && differ(i, i + std::size_t(w))) edge_[i] = edge_[i + std::size_t(w)] = 1;
    }
  }
  pixels_.clear();
  directions_.clear();
  for (std::size_t i = 0; i < edge_.size(); ++i) {
    if (!edge_[i]) continue;
    pixels_.push_back(i);
    const int u = int(i % std::size_t(w)), v = int(i / std::size_t(w));
    for (const auto& o : kOffsets) directions_.push_back(R_world_cam * subpixel_ray(u, v, o[0], o[1]));
  }
  if (pixels_.empty()) return 0;
  const std::size_t n = directions_.size();
  hits_.resize(n);
  samples_.resize(n);
  scene_.resize(n);
  caster.intersect(origin_world, directions_, hits_, max_distance_m);
  now.sample(hits_, samples_);
  assemble_scene_samples(caster, now, directions_, hits_, samples_, max_distance_m, scene_, mirrors_);
  for (std::size_t k = 0; k < pixels_.size(); ++k) {
    double sum = 0.0;
    for (int s = 0; s < kSubsamples; ++s) {
      const SceneSample& x = scene_[k * kSubsamples + std::size_t(s)];
      double l = table_.radiance_w_m2_sr(x.object_temperature_c);
      if (x.emissivity != 1.0)
        l = x.emissivity * l + (1.0 - x.emissivity) * table_.radiance_w_m2_sr(x.reflected_temperature_c);
      sum += l;
    }
    const double t = table_.temperature_c_from_radiance(sum / kSubsamples);
    scene[pixels_[k]] = {t, 1.0, t};
  }
  return pixels_.size();
}

}  // namespace thermolio::sim
