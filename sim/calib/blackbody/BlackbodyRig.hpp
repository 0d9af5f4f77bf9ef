#pragma once
// A simulated radiometric calibration bench (paper §3.2a, Fig. 2a): an extended-area blackbody (emissivity
// ~0.98) filling most of the camera's view, in front of a room at ambient temperature, driven to commanded
// set temperatures. The source approaches each set point to first order,
//   T(t) = T_set + (T_start - T_set) exp(-(t - t_command) / time_constant_s),
// from wherever the previous set point left it (the ambient at power-up), so the early frames of a dwell
// are not yet settled and a calibration must reject them. Frames are rendered through sim::ThermalImager:
// the camera's TRUE spectral response, NETD, optional fixed pattern and offset drift. The source reflects
// the room: L = eps L(T) + (1 - eps) L(T_ambient); the background is the room itself (emissivity 1 at the
// ambient). Seeded and deterministic: the same config and the same commands give the same frames.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/thermal/ThermalImager.hpp"

namespace thermolio::sim {

struct BlackbodyRigConfig {
  // Size, NETD, FPN, drift, seed (the true response is its default).
  ThermalImagerConfig imager = config::group(&imager, "imager");
  double source_emissivity =
      config::key(&source_emissivity, "source_emissivity", 0.98, {config::positive, 1.0},
                  "Emissivity of the blackbody's surface, (0, 1]");
  double ambient_temperature_c = config::key(
      &ambient_temperature_c, "ambient_temperature_c", 22.0,
      "Temperature of the room the source stands in and reflects, degC; inside the imager's table");
  // Size of the source in the image, as fractions of the image's width and height (centred).
  double source_width_fraction =
      config::key(&source_width_fraction, "source_width_fraction", 0.8, {config::positive, 1.0},
                  "Width of the source in the image, as a fraction of the image's width (centred)");
  double source_height_fraction =
      config::key(&source_height_fraction, "source_height_fraction", 0.8, {config::positive, 1.0},
                  "Height of the source in the image, as a fraction of the image's height (centred)");
  double time_constant_s =
      config::key(&time_constant_s, "time_constant_s", 60.0, config::positive,
                  "Time constant of the source's first-order approach to a set point, s");
  // The paper: > 15 min.
  double dwell_s = config::key(&dwell_s, "dwell_s", 600.0, config::positive,
                               "Time at each set point, seconds; 1 .. 1e5 frame intervals");
  double frame_interval_s = config::key(&frame_interval_s, "frame_interval_s", 5.0, config::positive,
                                        "One frame is captured every this long during a dwell, seconds");
  // The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
  // naming `where`.<key>.
  void validate(const std::string& where = "BlackbodyRigConfig") const;
};

struct BlackbodyFrame {
  double time_s = 0;                // since power-up (the imager's clock)
  double source_temperature_c = 0;  // truth: the source's surface at that instant
};

struct BlackbodyDwell {
  double set_temperature_c = 0;
  std::vector<BlackbodyFrame> truth;  // per frame
  std::vector<cv::Mat1w> frames;      // DN, one per truth entry
};

class BlackbodyRig {
 public:
  // Throws std::invalid_argument naming the field.
  explicit BlackbodyRig(const BlackbodyRigConfig& config = {});

  const BlackbodyRigConfig& config() const { return config_; }
  // The camera's ground truth (true response, K, B).
  const ThermalImager& imager() const { return imager_; }
  // Where the source is in the image (truth).
  cv::Rect source_px() const { return source_px_; }
  double source_temperature_c() const { return source_c_; }
  double time_s() const { return time_s_; }

  // Commands the source to set_temperature_c and captures the dwell's frames (dwell_s / frame_interval_s
  // frames, the first one frame_interval_s after the command). Throws std::invalid_argument when the set
  // temperature is not finite or outside the imager's table.
  BlackbodyDwell dwell(double set_temperature_c);

 private:
  BlackbodyRigConfig config_;
  ThermalImager imager_;
  cv::Rect source_px_;
  double source_c_;
  double time_s_ = 0.0;
  std::vector<SceneSample> scene_;
};

}  // namespace thermolio::sim
