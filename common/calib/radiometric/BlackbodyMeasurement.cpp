#include "common/calib/radiometric/BlackbodyMeasurement.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "common/radiometry/GainOffsetFit.hpp"
#include "common/radiometry/RadiometricModel.hpp"

namespace thermolio::calib {
namespace {

std::string name_of(double reference_c) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "set point %.2f C", reference_c);
  return buf;
}

}  // namespace

void BlackbodyMeasurementConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  if (nominal_band_max_um <= nominal_band_min_um) {
    config::refuse(where, "nominal_band_max_um", nominal_band_max_um, "must be above nominal_band_min_um");
  }
}

std::vector<CalibrationSample> BlackbodyMeasurementResult::samples() const {
  std::vector<CalibrationSample> out;
  for (const SetPointMeasurement& m : set_points)
    if (m.settled) out.push_back({m.reference_temperature_c, m.mean_dn, m.validation});
  return out;
}

BlackbodyMeasurement::BlackbodyMeasurement(const BlackbodyMeasurementConfig& config) : config_(config) {
  config_.validate();
}

void BlackbodyMeasurement::measure(std::size_t order, const SetPointCapture& capture, const SourceRoi& roi) {
  Measured m{order, capture.reference_temperature_c, capture.validation, {}};
  m.frames.reserve(capture.frames.size());
  for (std::size_t i = 0; i < capture.frames.size(); ++i)
    m.frames.push_back(roi_statistics(capture.frames[i], roi.roi_mask, capture.times_s[i]));
  measured_.push_back(std::move(m));
}

void BlackbodyMeasurement::add(SetPointCapture capture) {
  const std::string name = name_of(capture.reference_temperature_c);
  if (!std::isfinite(capture.reference_temperature_c) || capture.reference_temperature_c <= -273.15)
    throw std::invalid_argument(name + ": the reference temperature is not a finite temperature");
  if (capture.frames.empty()) throw std::invalid_argument(name + ": no frames");
  if (capture.frames.size() != capture.times_s.size())
    throw std::invalid_argument(name + ": " + std::to_string(capture.frames.size()) + " frames but " +
                                std::to_string(capture.times_s.size()) + " times");
  if (image_size_.empty()) image_size_ = capture.frames.front().size();
  for (std::size_t i = 0; i < capture.frames.size(); ++i) {
    if (capture.frames[i].size() != image_size_ || capture.frames[i].empty()) {
      throw std::invalid_argument(name + ": frame " + std::to_string(i) + " is " +
                                  std::to_string(capture.frames[i].cols) + "x" +
                                  std::to_string(capture.frames[i].rows) + ", the calibration's frames " +
                                  std::to_string(image_size_.width) + "x" + std::to_string(image_size_.height));
    }
    if (!std::isfinite(capture.times_s[i]) || (i > 0 && !(capture.times_s[i] > capture.times_s[i - 1])))
      throw std::invalid_argument(name + ": frame times are not finite and increasing at frame " + std::to_string(i));
  }
  const std::size_t order = set_point_count();
  if (!roi_ && config_.given_roi_px) roi_ = given_roi(*config_.given_roi_px, image_size_);
  if (!roi_) {
    // The mean of the last frames: the settled source, with the noise averaged down.
    const std::size_t n = std::min(config_.locate_frames, capture.frames.size());
    cv::Mat1d sum = cv::Mat1d::zeros(image_size_);
    for (std::size_t i = capture.frames.size() - n; i < capture.frames.size(); ++i)
      cv::accumulate(capture.frames[i], sum);
    cv::Mat1w mean;
    sum.convertTo(mean, CV_16U, 1.0 / static_cast<double>(n));
    roi_ = locate_source(mean, config_.roi);
  }
  if (!roi_) {
    deferred_.emplace_back(order, std::move(capture));
    return;
  }
  measure(order, capture, *roi_);
  for (auto& [o, c] : deferred_) measure(o, c, *roi_);
  deferred_.clear();
}

BlackbodyMeasurementResult BlackbodyMeasurement::finish(const BlackbodySource& source) {
  if (!deferred_.empty()) {
    throw std::runtime_error("no set point shows the source against the background (all at room temperature?): "
                             "give the ROI (--roi x,y,w,h)");
  }
  if (measured_.size() < 2) {
    throw std::runtime_error("a radiometric calibration needs at least 2 set points, got " +
                             std::to_string(measured_.size()));
  }
  std::sort(measured_.begin(), measured_.end(), [](const Measured& a, const Measured& b) { return a.order < b.order; });
  // dDN/dT of every set point from a first fit of the last quarter of each set point's frames.
  std::vector<CalibrationSample> rough;
  for (const Measured& m : measured_) {
    const std::size_t n = std::max<std::size_t>(1, m.frames.size() / 4);
    double sum = 0;
    for (std::size_t i = m.frames.size() - n; i < m.frames.size(); ++i) sum += m.frames[i].mean_dn;
    rough.push_back({m.reference_c, sum / static_cast<double>(n), false});
  }
  radiometry::RadiometricParameters nominal;
  nominal.band_min_um = config_.nominal_band_min_um;
  nominal.band_max_um = config_.nominal_band_max_um;
  const LinearBandFit first = fit_linear_band(rough, source, nominal);
  const radiometry::RadiometricModel model(first.parameters);

  BlackbodyMeasurementResult result;
  result.roi = *roi_;
  result.all_settled = true;
  for (const Measured& m : measured_) {
    SetPointMeasurement s =
        analyse_set_point(m.reference_c, m.frames, model.dn_per_kelvin(m.reference_c), config_.settle);
    s.validation = m.validation;
    if (!s.settled && result.all_settled) {
      result.all_settled = false;
      result.verdict = s.verdict;
    }
    result.set_points.push_back(std::move(s));
  }
  return result;
}

}  // namespace thermolio::calib
