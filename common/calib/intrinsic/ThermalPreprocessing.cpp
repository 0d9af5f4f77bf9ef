#include "common/calib/intrinsic/ThermalPreprocessing.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/util/Percentile.hpp"

namespace thermolio::calib {

void validate(const ThermalPreprocessConfig& c, const std::string& where) {
  config::validate_keys(c, where);
  if (c.high_percentile <= c.low_percentile) {
    config::refuse(where, "high_percentile", c.high_percentile, "must be above low_percentile");
  }
}

namespace {

cv::Mat single_channel(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  if ((image.channels() == 3 || image.channels() == 4) &&
      (image.depth() == CV_8U || image.depth() == CV_16U)) {
    cv::Mat grey;
    cv::cvtColor(image, grey, image.channels() == 3 ? cv::COLOR_BGR2GRAY : cv::COLOR_BGRA2GRAY);
    return grey;
  }
  throw std::invalid_argument("thermal preprocessing: unsupported image type (" +
                              std::to_string(image.channels()) + " channels of depth " +
                              std::to_string(image.depth()) + "); expected one channel or 8/16-bit colour");
}

struct Stretch {
  cv::Mat values;  // CV_64FC1
  double low = 0, high = 0;
};

Stretch percentile_stretch(const cv::Mat& image, const ThermalPreprocessConfig& config) {
  validate(config);
  if (image.empty()) throw std::invalid_argument("thermal preprocessing: the image is empty");
  cv::Mat grey = single_channel(image);
  const int depth = grey.depth();
  if (depth != CV_8U && depth != CV_16U && depth != CV_32F && depth != CV_64F) {
    throw std::invalid_argument("thermal preprocessing: unsupported depth " + std::to_string(depth) +
                                " (expected 8/16-bit unsigned or float)");
  }
  cv::Mat values;
  grey.convertTo(values, CV_64F);
  if (!cv::checkRange(values))
    throw std::invalid_argument("thermal preprocessing: the image holds NaN or infinity");
  // Percentiles from every 4th pixel in both directions: 1/16 of a 640 x 512 frame is 20 000 samples, enough
  // for 0.5 % tails, at a sixteenth of the sort.
  std::vector<double> samples;
  const int step = values.rows * values.cols > 40000 ? 4 : 1;
  for (int v = 0; v < values.rows; v += step) {
    const double* row = values.ptr<double>(v);
    for (int u = 0; u < values.cols; u += step) samples.push_back(row[u]);
  }
  std::sort(samples.begin(), samples.end());
  constexpr auto kNearest = util::PercentileMethod::kNearest;
  return {values, util::sorted_percentile(samples, config.low_percentile, kNearest),
          util::sorted_percentile(samples, config.high_percentile, kNearest)};
}

}  // namespace

cv::Mat normalize_to_8bit(const cv::Mat& image, const ThermalPreprocessConfig& config) {
  const Stretch s = percentile_stretch(image, config);
  cv::Mat out;
  if (!(s.high > s.low)) return cv::Mat(s.values.size(), CV_8UC1, cv::Scalar(128));
  const double scale = 255.0 / (s.high - s.low);
  s.values.convertTo(out, CV_8U, scale, -s.low * scale);  // saturate_cast clips to [0, 255]
  return out;
}

cv::Mat normalize_to_float(const cv::Mat& image, const ThermalPreprocessConfig& config) {
  const Stretch s = percentile_stretch(image, config);
  cv::Mat out;
  if (!(s.high > s.low)) return cv::Mat(s.values.size(), CV_32FC1, cv::Scalar(128));
  const double scale = 255.0 / (s.high - s.low);
  s.values.convertTo(out, CV_32F, scale, -s.low * scale);
  return out;
}

cv::Mat preprocess_for_detection(const cv::Mat& image, bool invert, const ThermalPreprocessConfig& config) {
  cv::Mat out = normalize_to_8bit(image, config);
  if (invert) cv::bitwise_not(out, out);
  if (config.clahe_clip_limit > 0.0) {
    const cv::Ptr<cv::CLAHE> clahe =
        cv::createCLAHE(config.clahe_clip_limit, cv::Size(config.clahe_tiles, config.clahe_tiles));
    cv::Mat equalised;
    clahe->apply(out, equalised);
    out = equalised;
  }
  return out;
}

}  // namespace thermolio::calib
