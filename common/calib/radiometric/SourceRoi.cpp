#include "common/calib/radiometric/SourceRoi.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "common/util/Percentile.hpp"

namespace thermolio::calib {
namespace {

double median_of(const cv::Mat1w& region) {
  std::vector<std::uint16_t> v;
  v.reserve(region.total());
  for (int r = 0; r < region.rows; ++r) {
    const auto* row = region.ptr<std::uint16_t>(r);
    v.insert(v.end(), row, row + region.cols);
  }
  return util::percentile(v, 50, util::PercentileMethod::kNearest);  // the upper median of an even count
}

double border_median(const cv::Mat1w& frame, int border) {
  std::vector<std::uint16_t> v;
  for (int r = 0; r < frame.rows; ++r) {
    const auto* row = frame.ptr<std::uint16_t>(r);
    const bool full = r < border || r >= frame.rows - border;
    for (int c = 0; c < frame.cols; ++c) {
      if (full || c < border || c >= frame.cols - border) v.push_back(row[c]);
    }
  }
  return util::percentile(v, 50, util::PercentileMethod::kNearest);
}

void fail(std::string* why, const std::string& text) {
  if (why) *why = text;
}

}  // namespace

void SourceRoiConfig::validate(const std::string& where) const { config::validate_keys(*this, where); }

std::optional<SourceRoi> locate_source(const cv::Mat1w& frame, const SourceRoiConfig& config, std::string* why) {
  config.validate();
  if (frame.empty()) throw std::invalid_argument("locate_source: empty frame");
  if (frame.rows <= 2 * config.border_px + 2 || frame.cols <= 2 * config.border_px + 2) {
    throw std::invalid_argument("locate_source: frame " + std::to_string(frame.cols) + "x" +
                                std::to_string(frame.rows) + " is too small for a border of " +
                                std::to_string(config.border_px) + " px");
  }
  const int side = std::max(3, static_cast<int>(config.centre_fraction * std::min(frame.rows, frame.cols)));
  const cv::Rect centre((frame.cols - side) / 2, (frame.rows - side) / 2, side, side);
  const double source_dn = median_of(frame(centre));
  const double background_dn = border_median(frame, config.border_px);
  const double contrast = source_dn - background_dn;
  if (std::abs(contrast) < config.min_contrast_dn) {
    fail(why, "the image centre differs from the border by " + std::to_string(contrast) + " DN (< " +
                  std::to_string(config.min_contrast_dn) + "): no source stands out");
    return std::nullopt;
  }
  // The pixels on the source's side of the midway level; an opening then a closing with a 3x3 square
  // removes isolated pixels the temporal noise put on the wrong side (a low-contrast source) while leaving
  // a rectangular source's corners exactly where they are (a median filter would round them off).
  cv::Mat1f level;
  const double sign = contrast > 0 ? 1.0 : -1.0;
  frame.convertTo(level, CV_32F, sign, -sign * 0.5 * (source_dn + background_dn));
  cv::Mat1b candidate = level > 0.0f;
  const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::morphologyEx(candidate, candidate, cv::MORPH_OPEN, square);
  cv::morphologyEx(candidate, candidate, cv::MORPH_CLOSE, square);
  cv::Mat1i labels;
  cv::connectedComponents(candidate, labels, 8, CV_32S);
  const int centre_label = labels(frame.rows / 2, frame.cols / 2);
  if (centre_label == 0) {
    fail(why, "the image centre is not on the source");
    return std::nullopt;
  }
  SourceRoi roi;
  roi.located = true;
  roi.contrast_dn = contrast;
  roi.source_mask = labels == centre_label;
  roi.source_pixels = cv::countNonZero(roi.source_mask);
  roi.source_bounds_px = cv::boundingRect(roi.source_mask);
  if (roi.source_pixels < config.min_source_fraction_of_image * static_cast<double>(frame.total())) {
    fail(why, "the source covers only " + std::to_string(roi.source_pixels) + " px of " +
                  std::to_string(frame.total()));
    return std::nullopt;
  }
  // Distance of every source pixel to the nearest non-source pixel (the image outside counts as
  // non-source); the ROI keeps the innermost roi_fraction_of_source of them.
  cv::Mat1b padded;
  cv::copyMakeBorder(roi.source_mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, 0);
  cv::Mat1f distance;
  cv::distanceTransform(padded, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  distance = distance(cv::Rect(1, 1, frame.cols, frame.rows)).clone();
  std::vector<float> inside;
  inside.reserve(static_cast<std::size_t>(roi.source_pixels));
  for (int r = 0; r < frame.rows; ++r)
    for (int c = 0; c < frame.cols; ++c)
      if (roi.source_mask(r, c)) inside.push_back(distance(r, c));
  const auto keep = static_cast<std::size_t>(std::ceil(config.roi_fraction_of_source * static_cast<double>(inside.size())));
  std::vector<float> sorted = inside;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() - keep), sorted.end());
  const float threshold = sorted[sorted.size() - keep];
  roi.roi_mask = (distance >= threshold) & roi.source_mask;
  roi.roi_pixels = cv::countNonZero(roi.roi_mask);
  roi.roi_fraction_of_source = static_cast<double>(roi.roi_pixels) / roi.source_pixels;
  return roi;
}

SourceRoi given_roi(const cv::Rect& roi_px, const cv::Size& image_size) {
  if (roi_px.width <= 0 || roi_px.height <= 0 || roi_px.x < 0 || roi_px.y < 0 ||
      roi_px.x + roi_px.width > image_size.width || roi_px.y + roi_px.height > image_size.height) {
    throw std::invalid_argument("ROI " + std::to_string(roi_px.x) + "," + std::to_string(roi_px.y) + "," +
                                std::to_string(roi_px.width) + "," + std::to_string(roi_px.height) +
                                " (x,y,w,h) is empty or not inside the " + std::to_string(image_size.width) +
                                "x" + std::to_string(image_size.height) + " image");
  }
  SourceRoi roi;
  roi.source_bounds_px = roi_px;
  roi.source_mask = cv::Mat1b::zeros(image_size);
  roi.source_mask(roi_px).setTo(255);
  roi.roi_mask = roi.source_mask.clone();
  roi.source_pixels = roi.roi_pixels = roi_px.area();
  roi.roi_fraction_of_source = 1.0;
  return roi;
}

}  // namespace thermolio::calib
