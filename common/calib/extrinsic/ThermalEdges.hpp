#pragma once
// The camera side of the targetless LiDAR-thermal extrinsic calibration (paper §3.3 a): edges of a thermal
// image by a "modified Canny". A thermal camera sees temperature gradients, not visible texture, so the
// detector works on the temperature image in degC and its thresholds are physical:
//   1. robust normalisation: temperatures are clipped to a percentile range, so a few very hot or cold
//      pixels (sun glint, sky) neither set the gradient thresholds nor ring through the smoothing;
//      non-finite pixels are filled and no edge is reported next to them;
//   2. Gaussian smoothing (the NETD noise would otherwise produce a carpet of weak edges);
//   3. Sobel gradients in K/px, Canny hysteresis with thresholds taken from the gradient-magnitude
//      distribution (percentiles of the magnitudes), never below what the minimum contrast implies;
//   4. a minimum contrast in K across each edge pixel (temperature difference on the two sides along the
//      gradient), which rejects gradients of slow temperature ramps;
//   5. removal of short segments (connected edge pixels fewer than a minimum length);
//   6. sub-pixel localisation of each edge pixel along its gradient (parabola through the gradient
//      magnitude), so a step between two pixel columns is not biased by half a pixel towards one side.
#include <Eigen/Core>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct ThermalEdgeConfig {
  // Robust normalisation: percentiles of the finite temperatures the image is clipped to.
  double clip_low_pct = config::key(&clip_low_pct, "clip_low_pct", 0.5, config::interval(0, true, 50, false),
                                    "Temperatures below this percentile of the image are clipped to it, %");
  double clip_high_pct =
      config::key(&clip_high_pct, "clip_high_pct", 99.5, config::interval(50, false, 100, true),
                  "Temperatures above this percentile of the image are clipped to it, %");
  // Gaussian smoothing before the gradients (sigma in pixels; 0 turns it off).
  double smoothing_sigma_px =
      config::key(&smoothing_sigma_px, "smoothing_sigma_px", 1.0, {0.0, 20.0},
                  "Sigma of the Gaussian smoothing before the gradients, pixels (0: none)");
  // Canny thresholds: the high threshold is this percentile of the gradient magnitudes over the image,
  // the low one high * low_high_ratio; both at least min_gradient_k_per_px.
  double high_threshold_pct =
      config::key(&high_threshold_pct, "high_threshold_pct", 90.0, config::interval(0, false, 100, false),
                  "Canny's high threshold is this percentile of the image's gradient magnitudes, %");
  double low_high_ratio = config::key(&low_high_ratio, "low_high_ratio", 0.4, {config::positive, 1.0},
                                      "Canny's low threshold as a fraction of the high one");
  double min_gradient_k_per_px =
      config::key(&min_gradient_k_per_px, "min_gradient_k_per_px", 0.1, config::positive,
                  "Floor of both Canny thresholds, kelvin per pixel");
  // Minimum temperature difference across an edge pixel: the smoothed temperatures at
  // +-contrast_offset_px along the gradient must differ by at least min_contrast_k.
  double min_contrast_k = config::key(&min_contrast_k, "min_contrast_k", 0.5, config::non_negative,
                                      "Least temperature difference across an edge pixel, kelvin");
  double contrast_offset_px =
      config::key(&contrast_offset_px, "contrast_offset_px", 2.5, {config::positive, 20.0},
                  "The contrast is taken between the two sides this far along the gradient, pixels");
  // Connected edge segments (8-neighbourhood) with fewer pixels are dropped.
  int min_segment_length_px =
      config::key(&min_segment_length_px, "min_segment_length_px", 15, config::at_least(1),
                  "Connected edge segments with fewer pixels are dropped");
  // Edge pixels within this distance of the image border or of a non-finite pixel are dropped (the
  // smoothing and Sobel kernels see padding there).
  int border_margin_px =
      config::key(&border_margin_px, "border_margin_px", 3, config::at_least(1),
                  "Edge pixels this close to the image border or a non-finite pixel are dropped, pixels");
  // Sub-pixel localisation along the gradient (step 6 above).
  bool subpixel = config::key(&subpixel, "subpixel", true,
                              "Locate each edge pixel to a fraction of a pixel along its gradient");

  // The keys' own checks; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
  void validate(const std::string& where = "extrinsic.thermal_edges") const;
};

struct ThermalEdges {
  cv::Mat1b mask;                              // 255 on edge pixels, same size as the input image
  std::vector<Eigen::Vector2d> pixels;          // (u, v) per edge pixel, sub-pixel when configured
  std::vector<Eigen::Vector2d> gradient_dir;    // unit temperature gradient (towards warmer) per pixel
  std::vector<double> contrast_k;               // temperature difference across the edge per pixel
  double high_threshold_k_per_px = 0;           // the Canny thresholds that were used
  double low_threshold_k_per_px = 0;
};

// Throws std::invalid_argument when the image is empty, smaller than the kernels need, or has no finite
// pixel, and when the config is invalid. An image without edges returns an empty set (not an error: the
// solver gives the verdict).
ThermalEdges detect_thermal_edges(const cv::Mat1f& temperature_c, const ThermalEdgeConfig& config = {});

}  // namespace thermolio::calib
