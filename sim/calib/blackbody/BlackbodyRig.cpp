#include "sim/calib/blackbody/BlackbodyRig.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace thermolio::sim {

void BlackbodyRigConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  using config::refuse;
  if (ambient_temperature_c < imager.table.min_temperature_c ||
      ambient_temperature_c > imager.table.max_temperature_c)
    refuse(where, "ambient_temperature_c", ambient_temperature_c, "must be inside the imager's table");
  if (dwell_s < frame_interval_s || dwell_s / frame_interval_s > 1e5) {
    refuse(where, "dwell_s", dwell_s, "must be at least one frame interval and at most 1e5 of them");
  }
}

BlackbodyRig::BlackbodyRig(const BlackbodyRigConfig& config)
    : config_((config.validate(), config)), imager_(config.imager), source_c_(config.ambient_temperature_c) {
  const int w = config_.imager.width_px, h = config_.imager.height_px;
  const int sw = std::max(1, static_cast<int>(std::lround(config_.source_width_fraction * w)));
  const int sh = std::max(1, static_cast<int>(std::lround(config_.source_height_fraction * h)));
  source_px_ = cv::Rect((w - sw) / 2, (h - sh) / 2, sw, sh);
  scene_.assign(imager_.pixel_count(), SceneSample{config_.ambient_temperature_c, 1.0, config_.ambient_temperature_c});
}

BlackbodyDwell BlackbodyRig::dwell(double set_temperature_c) {
  const auto& table = config_.imager.table;
  if (!std::isfinite(set_temperature_c) || set_temperature_c < table.min_temperature_c ||
      set_temperature_c > table.max_temperature_c) {
    throw std::invalid_argument("BlackbodyRig::dwell: set temperature " + std::to_string(set_temperature_c) +
                                " C is outside the imager's range " + std::to_string(table.min_temperature_c) + ".." +
                                std::to_string(table.max_temperature_c) + " C");
  }
  BlackbodyDwell d;
  d.set_temperature_c = set_temperature_c;
  const double start_c = source_c_, command_s = time_s_;
  const auto frames = static_cast<std::size_t>(std::floor(config_.dwell_s / config_.frame_interval_s + 1e-9));
  const int w = config_.imager.width_px;
  for (std::size_t k = 1; k <= frames; ++k) {
    const double t = command_s + static_cast<double>(k) * config_.frame_interval_s;
    const double temperature =
        set_temperature_c + (start_c - set_temperature_c) * std::exp(-(t - command_s) / config_.time_constant_s);
    const SceneSample source{temperature, config_.source_emissivity, config_.ambient_temperature_c};
    for (int r = source_px_.y; r < source_px_.y + source_px_.height; ++r)
      for (int c = source_px_.x; c < source_px_.x + source_px_.width; ++c)
        scene_[static_cast<std::size_t>(r) * w + c] = source;
    cv::Mat1w frame(config_.imager.height_px, w);
    imager_.render(scene_, t, std::span<std::uint16_t>(frame.ptr<std::uint16_t>(), imager_.pixel_count()));
    d.truth.push_back({t, temperature});
    d.frames.push_back(std::move(frame));
    source_c_ = temperature;
    time_s_ = t;
  }
  return d;
}

}  // namespace thermolio::sim
