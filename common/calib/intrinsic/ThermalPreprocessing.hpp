#pragma once
// Thermal preprocessing before chessboard detection (paper §3.2b): a heated board spans a few kelvin, i.e. a
// few hundred of 65536 DN, so OpenCV's detectors (8-bit, tuned for printed boards) need it stretched.
//   1. robust normalisation: the low/high percentiles of the frame map to 0/255 (clipped beyond), so a few
//   hot
//      or dead pixels cannot squash the board's contrast;
//   2. optional inversion: OpenCV expects dark squares framed by a light margin; whether the warm squares or
//      the margin read bright depends on the board and its surroundings, so the detector tries both;
//   3. contrast-limited adaptive histogram equalisation (CLAHE): evens out a board that is warmer on one side
//      (heater layout) and a background that is brighter than the board.
// Ordinary 8-bit photographs pass through the same steps (colour is converted to grey first).
#include <opencv2/core/mat.hpp>
#include <string>

#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct ThermalPreprocessConfig {
  double low_percentile =
      config::key(&low_percentile, "low_percentile", 0.5, {0.0, 100.0},
                  "This percentile of the frame's values maps to 0 of the 8-bit stretch, %");
  double high_percentile = config::key(&high_percentile, "high_percentile", 99.5, {0.0, 100.0},
                                       "This percentile of the frame's values maps to 255 of the 8-bit "
                                       "stretch, %; above low_percentile");
  // CLAHE clip limit (OpenCV's meaning: a multiple of the mean histogram bin); 0 turns CLAHE off.
  double clahe_clip_limit =
      config::key(&clahe_clip_limit, "clahe_clip_limit", 2.0, config::non_negative,
                  "CLAHE clip limit, a multiple of the mean histogram bin (OpenCV's meaning); 0: no CLAHE");
  int clahe_tiles =
      config::key(&clahe_tiles, "clahe_tiles", 8, config::at_least(1), "CLAHE tiles per image side");
};

// The keys' own checks and the rules across keys; throws config::KeyRefused (an std::invalid_argument)
// naming `where`.<key>.
void validate(const ThermalPreprocessConfig& config,
              const std::string& where = "intrinsic.detector.preprocess");

// One channel of any depth (8/16-bit unsigned, 32/64-bit float) or 3/4-channel 8/16-bit colour -> 8 bit by
// the percentile stretch. Throws std::invalid_argument for an empty image, another type, or non-finite
// floats; a flat image (high == low) gives mid-grey.
cv::Mat normalize_to_8bit(const cv::Mat& image, const ThermalPreprocessConfig& config);

// The same stretch without rounding or clipping, as CV_32FC1 (0 and 255 at the percentiles): what the
// sub-pixel corner refinement reads, so 8-bit quantisation does not move corners.
cv::Mat normalize_to_float(const cv::Mat& image, const ThermalPreprocessConfig& config);

// normalize_to_8bit, then inversion when `invert`, then CLAHE: the image the chessboard detector sees
// (CV_8UC1).
cv::Mat preprocess_for_detection(const cv::Mat& image, bool invert, const ThermalPreprocessConfig& config);

}  // namespace thermolio::calib
