#include "common/calib/radiometric/CalibrationPlot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

namespace thermolio::calib {
namespace {

const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kFit(180, 90, 20), kValidation(30, 30, 220),
    kOther(150, 150, 150);
const cv::Scalar kCurveColours[] = {{20, 140, 20}, {160, 40, 160}, {0, 140, 230}, {120, 120, 0}};
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  void pad(double fraction, double min_span) {
    if (!(hi >= lo)) lo = 0, hi = 1;
    double span = std::max(hi - lo, min_span);
    const double mid = 0.5 * (lo + hi);
    lo = mid - 0.5 * span * (1 + 2 * fraction);
    hi = mid + 0.5 * span * (1 + 2 * fraction);
  }
};

double nice_step(double span) {
  const double raw = span / 6.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * p) return m * p;
  return 10 * p;
}

std::string format(double v, double step) {
  char buf[32];
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
  std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < 1e-12 ? 0.0 : v);
  return buf;
}

struct Panel {
  cv::Rect area;  // plotting area in pixels
  Range x, y;
  cv::Point at(double xv, double yv) const {
    const double fx = (xv - x.lo) / (x.hi - x.lo), fy = (yv - y.lo) / (y.hi - y.lo);
    return {area.x + static_cast<int>(std::lround(fx * area.width)),
            area.y + area.height - static_cast<int>(std::lround(fy * area.height))};
  }
  void draw_axes(cv::Mat3b& img, const std::string& xlabel, const std::string& ylabel,
                 const std::vector<std::string>& title) const {
    const double sx = nice_step(x.hi - x.lo), sy = nice_step(y.hi - y.lo);
    for (double v = std::ceil(x.lo / sx) * sx; v <= x.hi; v += sx) {
      const cv::Point p = at(v, y.lo);
      cv::line(img, {p.x, area.y}, {p.x, area.y + area.height}, kGrid, 1);
      cv::putText(img, format(v, sx), {p.x - 14, area.y + area.height + 18}, kFont, 0.42, kInk, 1, cv::LINE_AA);
    }
    for (double v = std::ceil(y.lo / sy) * sy; v <= y.hi; v += sy) {
      const cv::Point p = at(x.lo, v);
      cv::line(img, {area.x, p.y}, {area.x + area.width, p.y}, kGrid, 1);
      cv::putText(img, format(v, sy), {area.x - 62, p.y + 5}, kFont, 0.42, kInk, 1, cv::LINE_AA);
    }
    cv::rectangle(img, area, kInk, 1);
    cv::putText(img, xlabel, {area.x + area.width / 2 - 90, area.y + area.height + 42}, kFont, 0.5, kInk, 1, cv::LINE_AA);
    cv::putText(img, ylabel, {area.x - 62, area.y - 10}, kFont, 0.5, kInk, 1, cv::LINE_AA);
    for (std::size_t i = 0; i < title.size(); ++i) {
      const int y_px = area.y - 34 - 22 * static_cast<int>(title.size() - 1 - i);
      cv::putText(img, title[i], {area.x, y_px}, kFont, 0.52, kInk, 1, cv::LINE_AA);
    }
  }
};

void marker(cv::Mat3b& img, cv::Point p, const cv::Scalar& colour, bool filled) {
  cv::circle(img, p, 5, colour, filled ? cv::FILLED : 2, cv::LINE_AA);
}

}  // namespace

void CalibrationPlotConfig::validate(const std::string& where) const { config::validate_keys(*this, where); }

void write_calibration_plot(const std::string& png_path, const CalibrationPlotInput& input,
                            const CalibrationPlotConfig& config) {
  config.validate();
  if (input.evaluation.samples.empty()) throw std::invalid_argument("write_calibration_plot: no samples to plot");
  cv::Mat3b img(config.height_px, config.width_px, cv::Vec3b(255, 255, 255));
  const int top = 130, bottom = 60, left = 80, gap = 110;
  const int panel_w = (config.width_px - 2 * left - gap + 40) / 2, panel_h = config.height_px - top - bottom - 20;

  // Left: DN against radiance with the line.
  Panel dn{{left, top, panel_w, panel_h}, {}, {}};
  for (const SampleResult& s : input.evaluation.samples) dn.x.add(s.radiance_w_m2_sr), dn.y.add(s.dn);
  for (const SampleResult& s : input.other_samples) dn.x.add(s.radiance_w_m2_sr), dn.y.add(s.dn);
  dn.x.pad(0.05, 1e-3);
  dn.y.pad(0.05, 1.0);
  char line1[160], line2[160];
  std::snprintf(line1, sizeof line1, "DN = K L + B: K %.3f DN/(W m-2 sr-1), B %.1f DN", input.parameters.gain_k,
                input.parameters.offset_b);
  std::snprintf(line2, sizeof line2, "L over the band %.3f - %.3f um", input.parameters.band_min_um,
                input.parameters.band_max_um);
  dn.draw_axes(img, "radiance L [W m-2 sr-1]", "DN", {line1, line2});
  const auto line_at = [&](double l) { return input.parameters.gain_k * l + input.parameters.offset_b; };
  cv::line(img, dn.at(dn.x.lo, line_at(dn.x.lo)), dn.at(dn.x.hi, line_at(dn.x.hi)), kFit, 1, cv::LINE_AA);
  for (const SampleResult& s : input.other_samples) marker(img, dn.at(s.radiance_w_m2_sr, s.dn), kOther, true);
  for (const SampleResult& s : input.evaluation.samples)
    marker(img, dn.at(s.radiance_w_m2_sr, s.dn), s.validation ? kValidation : kFit, !s.validation);

  // Right: the error curve.
  Panel err{{left + panel_w + gap, top, panel_w, panel_h}, {}, {}};
  for (const SampleResult& s : input.evaluation.samples) err.x.add(s.temperature_c), err.y.add(s.error_c);
  for (const SampleResult& s : input.other_samples) err.x.add(s.temperature_c), err.y.add(s.error_c);
  for (const ErrorCurve& c : input.curves)
    for (std::size_t i = 0; i < c.temperature_c.size() && i < c.error_c.size(); ++i)
      err.x.add(c.temperature_c[i]), err.y.add(c.error_c[i]);
  err.y.add(0.0);
  err.x.pad(0.03, 1.0);
  err.y.pad(0.08, 0.02);
  std::snprintf(line1, sizeof line1, "error dT = T_measured - T_reference");
  std::snprintf(line2, sizeof line2, "max |dT|: fit %.4f C, validation %.4f C", input.evaluation.max_abs_error_fit_c,
                input.evaluation.max_abs_error_validation_c);
  err.draw_axes(img, "reference temperature [C]", "dT [C]", {line1, line2});
  cv::line(img, err.at(err.x.lo, 0.0), err.at(err.x.hi, 0.0), kInk, 1);
  int legend_y = top + 18;
  const auto legend = [&](const std::string& text, const cv::Scalar& colour, bool filled, bool is_line) {
    const cv::Point p(err.area.x + err.area.width / 3, legend_y);
    if (is_line) {
      cv::line(img, {p.x - 6, p.y}, {p.x + 6, p.y}, colour, 2, cv::LINE_AA);
    } else {
      marker(img, p, colour, filled);
    }
    cv::putText(img, text, {p.x + 14, p.y + 5}, kFont, 0.45, kInk, 1, cv::LINE_AA);
    legend_y += 20;
  };
  for (std::size_t k = 0; k < input.curves.size(); ++k) {
    const ErrorCurve& c = input.curves[k];
    const cv::Scalar& colour = kCurveColours[k % std::size(kCurveColours)];
    for (std::size_t i = 1; i < c.temperature_c.size() && i < c.error_c.size(); ++i)
      cv::line(img, err.at(c.temperature_c[i - 1], c.error_c[i - 1]), err.at(c.temperature_c[i], c.error_c[i]), colour, 2,
               cv::LINE_AA);
    legend(c.label, colour, true, true);
  }
  for (const SampleResult& s : input.other_samples) marker(img, err.at(s.temperature_c, s.error_c), kOther, true);
  for (const SampleResult& s : input.evaluation.samples)
    marker(img, err.at(s.temperature_c, s.error_c), s.validation ? kValidation : kFit, !s.validation);
  legend("fitted set points", kFit, true, false);
  legend("validation set points (not fitted)", kValidation, false, false);
  if (!input.other_samples.empty()) legend(input.other_label, kOther, true, false);
  cv::putText(img, input.title, {left, 34}, kFont, 0.75, kInk, 2, cv::LINE_AA);

  bool ok = false;
  try {
    ok = cv::imwrite(png_path, img);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(png_path + ": cannot write the calibration plot: " + e.what());
  }
  if (!ok) throw std::runtime_error(png_path + ": cannot write the calibration plot");
}

}  // namespace thermolio::calib
