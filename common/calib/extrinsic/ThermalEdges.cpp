#include "common/calib/extrinsic/ThermalEdges.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/util/Percentile.hpp"

namespace thermolio::calib {
namespace {

// Bilinear sample, clamped to the image (callers stay inside the border margin; images have >= 2 columns
// and rows).
double bilinear(const cv::Mat1f& image, double u, double v) {
  u = std::clamp(u, 0.0, image.cols - 1.0);
  v = std::clamp(v, 0.0, image.rows - 1.0);
  const int u0 = std::min(static_cast<int>(u), image.cols - 2);
  const int v0 = std::min(static_cast<int>(v), image.rows - 2);
  const double a = u - u0, b = v - v0;
  return (1 - a) * (1 - b) * image(v0, u0) + a * (1 - b) * image(v0, u0 + 1) + (1 - a) * b * image(v0 + 1, u0) +
         a * b * image(v0 + 1, u0 + 1);
}

}  // namespace

void ThermalEdgeConfig::validate(const std::string& where) const { config::validate_keys(*this, where); }

ThermalEdges detect_thermal_edges(const cv::Mat1f& temperature_c, const ThermalEdgeConfig& config) {
  config.validate();
  const int min_side = 2 * config.border_margin_px + 8;
  if (temperature_c.empty()) throw std::invalid_argument("detect_thermal_edges: temperature image is empty");
  if (temperature_c.cols < min_side || temperature_c.rows < min_side) {
    throw std::invalid_argument("detect_thermal_edges: temperature image " + std::to_string(temperature_c.cols) +
                                "x" + std::to_string(temperature_c.rows) + " is smaller than " +
                                std::to_string(min_side) + "x" + std::to_string(min_side));
  }
  // 1. Robust normalisation: clip to percentiles of the finite pixels, fill the others with the median.
  cv::Mat1b invalid(temperature_c.size(), uint8_t{0});
  std::vector<float> finite;
  finite.reserve(temperature_c.total());
  for (int v = 0; v < temperature_c.rows; ++v) {
    for (int u = 0; u < temperature_c.cols; ++u) {
      const float t = temperature_c(v, u);
      if (std::isfinite(t)) {
        finite.push_back(t);
      } else {
        invalid(v, u) = 255;
      }
    }
  }
  if (finite.empty()) throw std::invalid_argument("detect_thermal_edges: temperature image has no finite pixel");
  constexpr auto kLinear = util::PercentileMethod::kLinear;
  const auto lo = static_cast<float>(util::percentile(finite, config.clip_low_pct, kLinear));
  const auto hi = static_cast<float>(util::percentile(finite, config.clip_high_pct, kLinear));
  const auto median = static_cast<float>(util::percentile(finite, 50.0, kLinear));
  cv::Mat1f clipped(temperature_c.size());
  for (int v = 0; v < temperature_c.rows; ++v) {
    for (int u = 0; u < temperature_c.cols; ++u) {
      const float t = temperature_c(v, u);
      clipped(v, u) = std::isfinite(t) ? std::clamp(t, lo, hi) : median;
    }
  }
  // 2. Smoothing.
  cv::Mat1f smooth;
  if (config.smoothing_sigma_px > 0) {
    cv::GaussianBlur(clipped, smooth, cv::Size(0, 0), config.smoothing_sigma_px, config.smoothing_sigma_px,
                     cv::BORDER_REPLICATE);
  } else {
    smooth = clipped;
  }
  // 3. Gradients in K/px (the 3x3 Sobel sums 8 times the central difference per pixel).
  cv::Mat1f gx, gy, magnitude;
  cv::Sobel(smooth, gx, CV_32F, 1, 0, 3, 1.0 / 8.0, 0, cv::BORDER_REPLICATE);
  cv::Sobel(smooth, gy, CV_32F, 0, 1, 3, 1.0 / 8.0, 0, cv::BORDER_REPLICATE);
  cv::magnitude(gx, gy, magnitude);

  ThermalEdges result;
  std::vector<float> magnitudes(magnitude.begin(), magnitude.end());
  const double high_pct_value = util::percentile(magnitudes, config.high_threshold_pct, kLinear);
  const double high = std::max(high_pct_value, config.min_gradient_k_per_px);
  const double low = std::max(high * config.low_high_ratio, config.min_gradient_k_per_px);
  result.high_threshold_k_per_px = high;
  result.low_threshold_k_per_px = low;
  result.mask = cv::Mat1b(temperature_c.size(), uint8_t{0});

  double max_gradient = 0;
  cv::minMaxLoc(cv::abs(gx), nullptr, &max_gradient);
  double max_gy = 0;
  cv::minMaxLoc(cv::abs(gy), nullptr, &max_gy);
  max_gradient = std::max({max_gradient, max_gy, high});
  // Canny on our own gradients: OpenCV takes them as 16-bit integers, so scale K/px to counts.
  const double counts_per_k = 30000.0 / max_gradient;
  cv::Mat dx16, dy16;
  gx.convertTo(dx16, CV_16S, counts_per_k);
  gy.convertTo(dy16, CV_16S, counts_per_k);
  cv::Mat1b canny;
  cv::Canny(dx16, dy16, canny, low * counts_per_k, high * counts_per_k, true);

  // Pixels the kernels saw padding or a non-finite neighbour for.
  cv::Mat1b excluded = invalid.clone();
  if (cv::countNonZero(invalid) > 0) {
    const int size = 2 * config.border_margin_px + 1;
    cv::dilate(invalid, excluded, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(size, size)));
  }
  // 4. Minimum contrast across the edge.
  cv::Mat1b kept(temperature_c.size(), uint8_t{0});
  const int m = config.border_margin_px;
  for (int v = m; v < temperature_c.rows - m; ++v) {
    for (int u = m; u < temperature_c.cols - m; ++u) {
      if (!canny(v, u) || excluded(v, u)) continue;
      const double g = magnitude(v, u);
      if (!(g > 0)) continue;
      const double du = gx(v, u) / g, dv = gy(v, u) / g;
      const double o = config.contrast_offset_px;
      const double contrast = bilinear(smooth, u + o * du, v + o * dv) - bilinear(smooth, u - o * du, v - o * dv);
      if (contrast >= config.min_contrast_k) kept(v, u) = 255;
    }
  }
  // 5. Short segments.
  cv::Mat1i labels;
  cv::Mat stats, centroids;
  const int count = cv::connectedComponentsWithStats(kept, labels, stats, centroids, 8, CV_32S);
  std::vector<bool> long_enough(static_cast<std::size_t>(count), false);
  for (int label = 1; label < count; ++label) {
    long_enough[static_cast<std::size_t>(label)] =
        stats.at<int>(label, cv::CC_STAT_AREA) >= config.min_segment_length_px;
  }
  // 6. Sub-pixel position along the gradient, and the output.
  for (int v = m; v < temperature_c.rows - m; ++v) {
    for (int u = m; u < temperature_c.cols - m; ++u) {
      if (!kept(v, u) || !long_enough[static_cast<std::size_t>(labels(v, u))]) continue;
      const double g = magnitude(v, u);
      const Eigen::Vector2d dir(gx(v, u) / g, gy(v, u) / g);
      Eigen::Vector2d pixel(u, v);
      if (config.subpixel) {
        const double before = bilinear(magnitude, u - dir.x(), v - dir.y());
        const double after = bilinear(magnitude, u + dir.x(), v + dir.y());
        const double curvature = before - 2.0 * g + after;
        if (curvature < 0) {
          const double offset = std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5);
          pixel += offset * dir;
        }
      }
      const double o = config.contrast_offset_px;
      result.mask(v, u) = 255;
      result.pixels.push_back(pixel);
      result.gradient_dir.push_back(dir);
      result.contrast_k.push_back(bilinear(smooth, u + o * dir.x(), v + o * dir.y()) -
                                  bilinear(smooth, u - o * dir.x(), v - o * dir.y()));
    }
  }
  return result;
}

}  // namespace thermolio::calib
