#include "sim/thermal/ThermalImager.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace thermolio::sim {
namespace {

// Nodes of the sigma-by-radiance table: sigma changes by a factor ~8 over the whole table, smoothly, so
// linear interpolation on 4096 nodes is exact to ~1e-6 relative.
constexpr std::size_t kSigmaNodes = 4096;
// A separate stream for the fixed pattern, so switching FPN on does not change the temporal noise.
constexpr std::uint64_t kFixedPatternStream = 0x9E3779B97F4A7C15ull;

const ThermalImagerConfig& validated(const ThermalImagerConfig& c) {
  config::validate_keys(c, "ThermalImagerConfig");
  return c;
}

}  // namespace

ThermalImager::ThermalImager(const ThermalImagerConfig& config)
    : config_(validated(config)),
      truth_(config.gain_dn_per_w_m2_sr, config.offset_dn, microbolometer_response(config.response),
             config.table),
      max_dn_(static_cast<std::uint16_t>((1u << config.bits) - 1u)),
      noise_(config.seed) {
  const auto& table = truth_.table();
  sigma_radiance_min_ = table.min_radiance_w_m2_sr();
  const double step = (table.max_radiance_w_m2_sr() - sigma_radiance_min_) / (kSigmaNodes - 1);
  sigma_radiance_inverse_step_ = 1.0 / step;
  sigma_last_index_ = static_cast<double>(kSigmaNodes - 1);
  sigma_by_radiance_.resize(kSigmaNodes);
  const double netd_k = 1e-3 * config_.netd_mk;
  for (std::size_t i = 0; i < kSigmaNodes; ++i) {
    const double radiance =
        std::min(sigma_radiance_min_ + static_cast<double>(i) * step, table.max_radiance_w_m2_sr());
    sigma_by_radiance_[i] = netd_k * truth_.dn_per_kelvin(table.temperature_c_from_radiance(radiance));
  }
  if (config_.fpn_sigma_dn > 0.0) {
    FastGaussian pattern(config_.seed ^ kFixedPatternStream);
    fpn_cos_.resize(pixel_count());
    fpn_sin_.resize(pixel_count());
    for (std::size_t i = 0; i < pixel_count(); ++i) {
      fpn_cos_[i] = static_cast<float>(pattern.next());
      fpn_sin_[i] = static_cast<float>(pattern.next());
    }
  }
}

void ThermalImager::throw_bad_emissivity(std::size_t pixel, double emissivity) {
  const std::string where = pixel == kNoPixel ? "scene sample" : "pixel " + std::to_string(pixel);
  throw std::invalid_argument("ThermalImager: " + where + ": emissivity must be in (0, 1], got " +
                              std::to_string(emissivity));
}

double ThermalImager::ideal_dn(const SceneSample& sample) const {
  return truth_.dn_from_radiance(observed_radiance(sample, kNoPixel));
}

double ThermalImager::fixed_pattern_dn(std::size_t pixel, double time_s) const {
  if (fpn_cos_.empty() || pixel >= fpn_cos_.size()) return 0.0;
  const double angle = 2.0 * std::numbers::pi * time_s / config_.fpn_period_s;
  return config_.fpn_sigma_dn * (std::cos(angle) * fpn_cos_[pixel] + std::sin(angle) * fpn_sin_[pixel]);
}

void ThermalImager::render(std::span<const SceneSample> scene, double time_s,
                           std::span<std::uint16_t> frame) {
  if (scene.size() != pixel_count()) {
    throw std::invalid_argument("ThermalImager::render: scene has " + std::to_string(scene.size()) +
                                " samples, the image " + std::to_string(pixel_count()) + " pixels");
  }
  if (frame.size() != pixel_count()) {
    throw std::invalid_argument("ThermalImager::render: frame has " + std::to_string(frame.size()) +
                                " pixels, the image " + std::to_string(pixel_count()));
  }
  if (!std::isfinite(time_s) || time_s < 0.0) {
    throw std::invalid_argument("ThermalImager::render: time_s must be >= 0 and finite, got " +
                                std::to_string(time_s));
  }
  const double gain = truth_.gain_dn_per_w_m2_sr();
  const double offset = truth_.offset_dn() + config_.offset_drift_dn_per_min * time_s / 60.0;
  const bool noisy = config_.netd_mk > 0.0;
  const bool fpn = !fpn_cos_.empty();
  const double angle = 2.0 * std::numbers::pi * time_s / config_.fpn_period_s;
  const double fpn_c = config_.fpn_sigma_dn * std::cos(angle), fpn_s = config_.fpn_sigma_dn * std::sin(angle);
  const double top = static_cast<double>(max_dn_);
  std::size_t i = 0;
  // Neighbouring pixels very often see exactly the same thing (the sky, a uniform face: 98 % of a typical
  // frame's pixels repeat the previous pixel's sample), so the last radiance and noise sigma are reused for an
  // identical sample instead of looked up again. Same values, so the same frames.
  SceneSample last{std::nan(""), 0.0, 0.0};
  double last_radiance = 0.0, last_sigma = 0.0;
  try {
    for (; i < scene.size(); ++i) {
      const SceneSample& sample = scene[i];
      if (!(sample.object_temperature_c == last.object_temperature_c && sample.emissivity == last.emissivity &&
            sample.reflected_temperature_c == last.reflected_temperature_c)) {
        last_radiance = observed_radiance(sample, i);
        last_sigma = noisy ? noise_sigma_dn(last_radiance) : 0.0;
        last = sample;
      }
      const double radiance = last_radiance;
      double dn = gain * radiance + offset;
      if (noisy) dn += last_sigma * noise_.next();
      if (fpn) dn += fpn_c * fpn_cos_[i] + fpn_s * fpn_sin_[i];
      frame[i] = static_cast<std::uint16_t>(std::clamp(dn, 0.0, top) + 0.5);
    }
  } catch (const std::out_of_range& e) {
    throw std::out_of_range("ThermalImager::render: pixel " + std::to_string(i) + " (u " +
                            std::to_string(i % config_.width_px) + ", v " +
                            std::to_string(i / config_.width_px) + "): " + e.what());
  }
}

std::vector<std::uint16_t> ThermalImager::render(std::span<const SceneSample> scene, double time_s) {
  std::vector<std::uint16_t> frame(pixel_count());
  render(scene, time_s, frame);
  return frame;
}

}  // namespace thermolio::sim
