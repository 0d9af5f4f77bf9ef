#pragma once
// The simulated LWIR camera's detector and read-out: what DN a frame holds for a known scene (issue 3,
// "Thermal camera"). Per pixel (paper §3.2, with the camera's TRUE response, not the calibration's band):
//   L_observed = eps * L_true(T_object) + (1 - eps) * L_true(T_reflected)          (grey opaque surface)
//   DN = K * L_observed + B + FPN(pixel, t) + drift * t + n,   n ~ N(0, (NETD * dDN/dT(T_apparent))^2)
// rounded and clamped to [0, 2^bits - 1]. T_apparent is the blackbody temperature of L_observed, so the
// temporal noise of a blackbody scene is exactly NETD in temperature at every temperature.
// L_true comes from a BandRadianceTable (a look-up per pixel), the noise sigma from a table over radiance.
//
// Ground truth for the calibration: gain K and offset B are stated with respect to true_response()
// (MicrobolometerResponse: soft 7.7 / 13.6 um edges, cavity absorption, coating ripple). A calibration that
// assumes a rectangular 8-14 um band fits its own K', B' against this camera and inherits a small model
// error: fitted over 30..50 C (the paper's set points, noise-free) it reads within 13 mK there, but
// +0.27 K at 80 C and +1.04 K at -20 C (tests/unit/sim/thermal/TrueResponseTest prints the table).
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "common/radiometry/BandRadianceTable.hpp"
#include "common/radiometry/RadiometricModel.hpp"
#include "sim/thermal/FastGaussian.hpp"
#include "sim/thermal/MicrobolometerResponse.hpp"

namespace thermolio::sim {

// What one pixel looks at. A ray that misses every surface sees the sky: a blackbody at the sky's
// effective LWIR temperature (SceneSample::sky).
struct SceneSample {
  double object_temperature_c = 20.0;
  double emissivity = 1.0;                // (0, 1], in the camera's band
  double reflected_temperature_c = 20.0;  // of the surroundings the surface mirrors (ignored when eps = 1)
  static SceneSample sky(double sky_temperature_c) { return {sky_temperature_c, 1.0, sky_temperature_c}; }
};

struct ThermalImagerConfig {
  int width_px =
      config::key(&width_px, "width_px", 640, config::positive, "Image width, pixels (paper Table 1: 640)");
  int height_px = config::key(&height_px, "height_px", 512, config::positive,
                              "Image height, pixels (paper Table 1: 512)");
  // Temporal noise as a temperature (paper Table 1: < 35 mK at F1.0, 25 C). 0 turns the noise off.
  double netd_mk =
      config::key(&netd_mk, "netd_mk", 35.0, config::non_negative,
                  "Temporal noise as a temperature at every scene temperature, millikelvin (0: off)");
  // Truth gain and offset with respect to the true response: -20 C gives ~3005 DN, 25 C ~7089 DN,
  // +80 C ~15120 DN (inside 14 bits); -60 C sky ~1000 DN; 14 bits saturate at ~86 C, 16 bits at ~300 C.
  // dDN/dT is ~115 DN/K at 25 C, so NETD 35 mK is ~4 DN of noise.
  double gain_dn_per_w_m2_sr =
      config::key(&gain_dn_per_w_m2_sr, "gain_dn_per_w_m2_sr", 150.0, config::positive,
                  "True gain K of DN = K L + B, DN per W/(m^2 sr) of in-band radiance");
  double offset_dn = config::key(&offset_dn, "offset_dn", -150.0, "True offset B of DN = K L + B, DN");
  // 16 (Mono16) or 14 (Mono14: values 0..16383 in 16-bit words).
  int bits = config::key(&bits, "bits", 16, {"14 or 16", [](const int& b) { return b == 14 || b == 16; }},
                         "Bits per pixel: 16 (Mono16) or 14 (Mono14: 0 .. 16383 in 16-bit words)");
  MicrobolometerResponseConfig response = config::group(&response, "response");
  // Fixed-pattern noise: a per-pixel offset of this standard deviation (0: off). Uncorrected FPN of an
  // uncooled core wanders between shutter corrections, so the pattern turns slowly: it is
  // cos(w t) P1 + sin(w t) P2 for two fixed N(0, 1) patterns, with one turn per fpn_period_s; any instant
  // has the stated sigma, and the pattern decorrelates over a quarter period.
  double fpn_sigma_dn =
      config::key(&fpn_sigma_dn, "fpn_sigma_dn", 0.0, config::non_negative,
                  "Standard deviation of the slowly turning fixed-pattern offset, DN (0: off)");
  double fpn_period_s = config::key(&fpn_period_s, "fpn_period_s", 1800.0, config::positive,
                                    "One turn of the fixed pattern takes this long, seconds");
  // Offset drift of the whole frame (housing warming up), DN per minute of time_s (0: off).
  double offset_drift_dn_per_min = config::key(&offset_drift_dn_per_min, "offset_drift_dn_per_min", 0.0,
                                               "Offset drift of the whole frame, DN per minute (0: off)");
  // Range of scene temperatures the imager accepts (the L(T) table).
  radiometry::BandRadianceTableConfig table = config::group(&table, "table");
  // Same seed, same sequence of render calls: the same frames, on any platform (see FastGaussian).
  std::uint64_t seed =
      config::key(&seed, "seed", std::uint64_t{1}, "Seed of the temporal and fixed-pattern noise");
};

class ThermalImager {
 public:
  // Throws config::KeyRefused (an std::invalid_argument) naming the field its key's check refuses (a size
  // not positive, bits not 14 or 16, a negative noise, ...) or the response / table configuration refuses.
  explicit ThermalImager(const ThermalImagerConfig& config = {});

  const ThermalImagerConfig& config() const { return config_; }
  std::size_t pixel_count() const { return static_cast<std::size_t>(config_.width_px) * config_.height_px; }
  std::uint16_t max_dn() const { return max_dn_; }

  // Ground truth: the true response and the model DN = K L_true(T) + B with the truth K, B.
  const radiometry::SpectralResponse& true_response() const { return truth_.table().response(); }
  const radiometry::RadiometricModel& truth_model() const { return truth_; }

  // One frame, row-major, of the scene seen at time_s (seconds since power-up; drives FPN and drift).
  // Throws std::invalid_argument when scene.size() != pixel_count(), frame.size() != pixel_count(), time_s
  // is negative or not finite, or a pixel's emissivity is not in (0, 1] (naming the pixel);
  // std::out_of_range naming the pixel when a temperature is outside the table. On a throw the frame is
  // partly written and the noise stream has advanced.
  void render(std::span<const SceneSample> scene, double time_s, std::span<std::uint16_t> frame);
  std::vector<std::uint16_t> render(std::span<const SceneSample> scene, double time_s);

  // The noise-free, unrounded, unclamped DN of one pixel without FPN and drift: K * L_observed + B.
  // Throws as render() does for a bad emissivity or temperature.
  double ideal_dn(const SceneSample& sample) const;
  // Standard deviation of the temporal noise, DN, for a pixel seeing this radiance.
  double noise_sigma_dn(double observed_radiance_w_m2_sr) const {
    double position = (observed_radiance_w_m2_sr - sigma_radiance_min_) * sigma_radiance_inverse_step_;
    position = position < 0.0 ? 0.0 : (position > sigma_last_index_ ? sigma_last_index_ : position);
    std::int64_t i = static_cast<std::int64_t>(position);
    if (i > static_cast<std::int64_t>(sigma_by_radiance_.size()) - 2)
      i = static_cast<std::int64_t>(sigma_by_radiance_.size()) - 2;
    const double t = position - static_cast<double>(i);
    const double* s = sigma_by_radiance_.data() + i;
    return s[0] + t * (s[1] - s[0]);
  }
  // The fixed-pattern offset of a pixel at time_s (0 when FPN is off).
  double fixed_pattern_dn(std::size_t pixel, double time_s) const;

 private:
  double observed_radiance(const SceneSample& sample, std::size_t pixel) const {
    const double e = sample.emissivity;
    if (!(e > 0.0 && e <= 1.0)) [[unlikely]]
      throw_bad_emissivity(pixel, e);
    const auto& table = truth_.table();
    const double object = table.radiance_w_m2_sr(sample.object_temperature_c);
    if (e == 1.0) return object;
    return e * object + (1.0 - e) * table.radiance_w_m2_sr(sample.reflected_temperature_c);
  }
  // pixel kNoPixel: a single sample (ideal_dn), not part of a frame.
  static constexpr std::size_t kNoPixel = static_cast<std::size_t>(-1);
  [[noreturn]] static void throw_bad_emissivity(std::size_t pixel, double emissivity);

  ThermalImagerConfig config_;
  radiometry::RadiometricModel truth_;
  std::uint16_t max_dn_;
  FastGaussian noise_;
  // sigma_dn over a uniform radiance grid (linear interpolation).
  std::vector<double> sigma_by_radiance_;
  double sigma_radiance_min_ = 0, sigma_radiance_inverse_step_ = 0, sigma_last_index_ = 0;
  std::vector<float> fpn_cos_, fpn_sin_;  // the two N(0, 1) patterns; empty when FPN is off
};

}  // namespace thermolio::sim
