#include "clients/analyze/trajectory/TrajectoryPlot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "clients/analyze/trajectory/RelativeError.hpp"

namespace thermolio::analyze {

namespace {

const cv::Scalar kBackground(255, 255, 255), kGrid(225, 225, 225), kAxis(90, 90, 90), kText(30, 30, 30);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar bgr(const std::array<uint8_t, 3>& c) { return cv::Scalar(c[0], c[1], c[2]); }

// 1, 2 or 5 times a power of ten: grid steps a reader can count in.
double nice_step(double raw) {
  if (!(raw > 0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) return m * p;
  }
  return 10.0 * p;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", std::abs(v) < 1e-9 ? 0.0 : v);
  return buf;
}

struct Range {
  double lo = 0, hi = 0;
  void include(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  double span() const { return hi - lo; }
};

// The extent shown on one axis: truth and estimate, except that an estimate that runs away (a diverged
// run) is cut at the truth's extent widened by twice its span (at least 10 m) on each side, so the truth
// stays readable; the figures in the title say how far off it is.
Range range_of(const std::vector<cv::Point2d>& truth, const std::vector<cv::Point2d>& estimate, bool x) {
  const auto coordinate = [x](const cv::Point2d& p) { return x ? p.x : p.y; };
  Range t{coordinate(truth.front()), coordinate(truth.front())};
  for (const auto& p : truth) t.include(coordinate(p));
  const double reach = std::max(2.0 * t.span(), 10.0);
  Range r = t;
  for (const auto& p : estimate) r.include(std::clamp(coordinate(p), t.lo - reach, t.hi + reach));
  return r;
}

// Maps metres to pixels in a panel: x right, y up.
struct Axes {
  cv::Rect area;        // the plotting area (inside the axis labels)
  Range x, y;           // metres shown
  double sx = 1, sy = 1;

  cv::Point2d to_px(const cv::Point2d& m) const {
    return {area.x + (m.x - x.lo) * sx, area.y + area.height - (m.y - y.lo) * sy};
  }
};

// Fits the data in `area` with a margin; equal scales when `equal`; at least min_span_m per axis.
Axes make_axes(cv::Rect area, Range x, Range y, bool equal, double min_span_m) {
  for (Range* r : {&x, &y}) {
    const double pad = std::max(0.05 * r->span(), 0.5 * std::max(0.0, min_span_m - r->span()));
    r->lo -= pad;
    r->hi += pad;
  }
  Axes a{area, x, y, area.width / x.span(), area.height / y.span()};
  if (equal) {
    const double s = std::min(a.sx, a.sy);
    // Widen the tighter axis so the data stays centred.
    const double extra_x = (area.width / s - x.span()) / 2, extra_y = (area.height / s - y.span()) / 2;
    a.x.lo -= extra_x;
    a.x.hi += extra_x;
    a.y.lo -= extra_y;
    a.y.hi += extra_y;
    a.sx = a.sy = s;
  }
  return a;
}

void put_text(cv::Mat& img, const std::string& text, cv::Point at, double scale, cv::Scalar colour = kText,
              int thickness = 1) {
  cv::putText(img, text, at, kFont, scale, colour, thickness, cv::LINE_AA);
}

cv::Size text_size(const std::string& text, double scale, int thickness = 1) {
  int baseline = 0;
  return cv::getTextSize(text, kFont, scale, thickness, &baseline);
}

void draw_grid(cv::Mat& img, const Axes& a, const std::string& x_label, const std::string& y_label,
               double font) {
  const double step_x = nice_step(a.x.span() / 8), step_y = nice_step(a.y.span() / 6);
  for (double v = std::ceil(a.x.lo / step_x) * step_x; v <= a.x.hi; v += step_x) {
    const int px = static_cast<int>(std::lround(a.to_px({v, 0}).x));
    cv::line(img, {px, a.area.y}, {px, a.area.y + a.area.height}, kGrid, 1);
    const std::string t = number_text(v);
    put_text(img, t, {px - text_size(t, font).width / 2, a.area.y + a.area.height + int(22 * font / 0.5)}, font);
  }
  for (double v = std::ceil(a.y.lo / step_y) * step_y; v <= a.y.hi; v += step_y) {
    const int py = static_cast<int>(std::lround(a.to_px({0, v}).y));
    cv::line(img, {a.area.x, py}, {a.area.x + a.area.width, py}, kGrid, 1);
    const std::string t = number_text(v);
    put_text(img, t, {a.area.x - text_size(t, font).width - 8, py + text_size(t, font).height / 2}, font);
  }
  cv::rectangle(img, a.area, kAxis, 1);
  const cv::Size xs = text_size(x_label, font);
  put_text(img, x_label, {a.area.x + (a.area.width - xs.width) / 2, a.area.y + a.area.height + int(46 * font / 0.5)},
           font);
  put_text(img, y_label, {a.area.x - text_size(y_label, font).width / 2, a.area.y - int(10 * font / 0.5)}, font);
}

std::vector<cv::Point> to_pixels(const Axes& a, const std::vector<cv::Point2d>& metres) {
  std::vector<cv::Point> px;
  px.reserve(metres.size());
  // Sub-pixel precision (4 fractional bits) keeps dense tracks smooth.
  // Clamped far outside the image (OpenCV clips the lines) so a runaway estimate cannot overflow int.
  constexpr double kLimitPx = 1e6;
  for (const auto& m : metres) {
    const cv::Point2d p = a.to_px(m);
    px.emplace_back(static_cast<int>(std::lround(std::clamp(p.x, -kLimitPx, kLimitPx) * 16)),
                    static_cast<int>(std::lround(std::clamp(p.y, -kLimitPx, kLimitPx) * 16)));
  }
  return px;
}

std::vector<cv::Scalar> error_colours(const std::vector<double>& error_m, double max_m) {
  cv::Mat grey(1, static_cast<int>(error_m.size()), CV_8UC1);
  for (std::size_t i = 0; i < error_m.size(); ++i) {
    grey.at<uint8_t>(0, static_cast<int>(i)) =
        static_cast<uint8_t>(std::clamp(255.0 * error_m[i] / std::max(max_m, 1e-12), 0.0, 255.0));
  }
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_TURBO);
  std::vector<cv::Scalar> out;
  for (int i = 0; i < colour.cols; ++i) {
    const auto c = colour.at<cv::Vec3b>(0, i);
    out.emplace_back(c[0], c[1], c[2]);
  }
  return out;
}

void draw_track(cv::Mat& img, const Axes& a, const std::vector<cv::Point2d>& metres, cv::Scalar colour,
                int thickness, const std::vector<cv::Scalar>* per_point) {
  const std::vector<cv::Point> px = to_pixels(a, metres);
  cv::Mat view = img(a.area);   // clip to the plotting area
  const cv::Point offset(a.area.x * 16, a.area.y * 16);
  if (per_point == nullptr) {
    std::vector<cv::Point> local(px.size());
    for (std::size_t i = 0; i < px.size(); ++i) local[i] = px[i] - offset;
    cv::polylines(view, local, false, colour, thickness, cv::LINE_AA, 4);
  } else {
    for (std::size_t i = 1; i < px.size(); ++i) {
      cv::line(view, px[i - 1] - offset, px[i] - offset, (*per_point)[i], thickness, cv::LINE_AA, 4);
    }
  }
}

// Start: a ring; end: a square (filled for the estimate, an outline around it for the truth).
void draw_ends(cv::Mat& img, const Axes& a, const std::vector<cv::Point2d>& metres, cv::Scalar colour,
               int radius_px, bool filled) {
  if (metres.empty()) return;
  cv::Mat view = img(a.area);
  constexpr double kLimitPx = 1e6;
  const auto clamp_px = [&](cv::Point2d p) {
    return cv::Point2d(std::clamp(p.x, -kLimitPx, kLimitPx), std::clamp(p.y, -kLimitPx, kLimitPx));
  };
  const cv::Point2d start = clamp_px(a.to_px(metres.front())), end = clamp_px(a.to_px(metres.back()));
  const cv::Point origin(a.area.x, a.area.y);
  cv::circle(view, cv::Point(int(std::lround(start.x)), int(std::lround(start.y))) - origin, radius_px, colour, 2,
             cv::LINE_AA);
  const cv::Point e = cv::Point(int(std::lround(end.x)), int(std::lround(end.y))) - origin;
  cv::rectangle(view, cv::Rect(e.x - radius_px, e.y - radius_px, 2 * radius_px, 2 * radius_px), colour,
                filled ? cv::FILLED : 2);
}

void draw_scale_bar(cv::Mat& img, const Axes& a, double font) {
  const double bar_m = nice_step(a.x.span() / 6);
  const int bar_px = static_cast<int>(std::lround(bar_m * a.sx));
  const int x1 = a.area.x + a.area.width - 20, x0 = x1 - bar_px, y = a.area.y + a.area.height - 20;
  cv::rectangle(img, cv::Rect(x0, y - 4, bar_px, 8), kText, cv::FILLED);
  const std::string t = number_text(bar_m) + " m";
  put_text(img, t, {x0 + (bar_px - text_size(t, font).width) / 2, y - 12}, font);
}

}  // namespace

void write_trajectory_plot(const std::string& path, const TrajectoryEvaluation& ev,
                           const TrajectoryPlotConfig& config) {
  try {
    config::validate_keys(config, "plot");
  } catch (const config::KeyRefused& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  const auto& poses = ev.association.poses;
  if (poses.empty()) throw std::invalid_argument(path + ": nothing to plot (no associated poses)");
  const int W = config.width_px, H = config.height_px;
  const double s = std::min(W / 1600.0, H / 900.0);   // everything scales with the image
  const double font = 0.55 * s, title_font = 0.8 * s;
  cv::Mat img(H, W, CV_8UC3, kBackground);

  // The data: truth and ATE-aligned estimate, top view (x, y) and side view (along-track, z).
  std::vector<cv::Point2d> truth_top, est_top, truth_side, est_side;
  const std::vector<double> along = true_path_distance_m(poses);
  const Eigen::Isometry3d& T = ev.ate.alignment.T_truth_estimate;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d t = poses[i].T_world_truth.translation();
    const Eigen::Vector3d e = T * poses[i].T_world_estimate.translation();
    truth_top.emplace_back(t.x(), t.y());
    est_top.emplace_back(e.x(), e.y());
    truth_side.emplace_back(along[i], t.z());
    est_side.emplace_back(along[i], e.z());
  }

  // Title band: headline figures, the long RPE and the alignment, the legend.
  const int title_h = static_cast<int>(100 * s);
  char title[512];
  const RelativeError* rpe_long = ev.rpe.empty() ? nullptr : &ev.rpe.back();
  std::snprintf(title, sizeof(title), "%s%sATE RMSE %.2f cm | end drift %.3f %% | path %.1f m, %.1f s, %zu poses",
                config.label.c_str(), config.label.empty() ? "" : " - ", 100 * ev.ate.position_m.rmse,
                ev.end_drift.drift_pct, ev.path_length_m, ev.duration_s, poses.size());
  const int title_thickness = std::max(1, int(std::lround(2 * s)));
  double fitted_title_font = title_font;   // a long label shrinks the title rather than leave the image
  while (fitted_title_font > 0.3 && text_size(title, fitted_title_font, title_thickness).width > W - int(40 * s)) {
    fitted_title_font *= 0.95;
  }
  put_text(img, title, {int(20 * s), int(32 * s)}, fitted_title_font, kText, title_thickness);
  if (rpe_long != nullptr && rpe_long->segments > 0) {
    char sub[256];
    std::snprintf(sub, sizeof(sub), "RPE %g m: %.3f %%, %.4f deg/m (%zu segments) | aligned by %s",
                  rpe_long->segment_length_m, rpe_long->translation_mean_pct, rpe_long->rotation_mean_deg_per_m,
                  rpe_long->segments, to_string(ev.ate.alignment.method));
    put_text(img, sub, {int(20 * s), int(58 * s)}, font);
  }
  // Legend: one row under the title, clear of the data.
  const int legend_y = int(88 * s);
  int legend_x = int(20 * s);
  const auto legend_item = [&](cv::Scalar colour, const std::string& text) {
    cv::line(img, {legend_x, legend_y}, {legend_x + int(40 * s), legend_y}, colour, 3, cv::LINE_AA);
    put_text(img, text, {legend_x + int(50 * s), legend_y + int(6 * s)}, font);
    legend_x += int(50 * s) + text_size(text, font).width + int(40 * s);
  };
  legend_item(bgr(kTruthColourBgr), "truth (simulator)");
  std::vector<cv::Scalar> colours;
  if (config.colour_by_error) {
    colours = error_colours(ev.ate.position_error_m, ev.ate.position_m.max);
    // A colour bar instead of one swatch.
    const int bar_w = int(80 * s);
    std::vector<double> ramp(static_cast<std::size_t>(bar_w));
    for (int i = 0; i < bar_w; ++i) ramp[static_cast<std::size_t>(i)] = i;
    const std::vector<cv::Scalar> bar = error_colours(ramp, bar_w - 1);
    for (int i = 0; i < bar_w; ++i) {
      cv::line(img, {legend_x + i, legend_y - 5}, {legend_x + i, legend_y + 5}, bar[static_cast<std::size_t>(i)], 1);
    }
    char text[128];
    std::snprintf(text, sizeof(text), "estimate, SE(3)-aligned, by ATE error 0 .. %.2f cm", 100 * ev.ate.position_m.max);
    put_text(img, text, {legend_x + bar_w + int(10 * s), legend_y + int(6 * s)}, font);
    legend_x += bar_w + int(10 * s) + text_size(text, font).width + int(40 * s);
  } else {
    legend_item(bgr(kEstimateColourBgr), "estimate, SE(3)-aligned");
  }
  put_text(img, "o start   [] end", {legend_x, legend_y + int(6 * s)}, font);

  // Panels: top view left (equal axes), side view right.
  const int margin_l = int(80 * s), margin_b = int(70 * s), margin_t = int(36 * s), gap = int(60 * s);
  const int panel_top = title_h + margin_t, panel_h = H - panel_top - margin_b;
  const int top_w = int((W - 2 * margin_l - gap) * 0.58), side_w = W - 2 * margin_l - gap - top_w - int(20 * s);
  const cv::Rect top_area(margin_l, panel_top, top_w, panel_h);
  const cv::Rect side_area(margin_l + top_w + gap + margin_l, panel_top, side_w, panel_h);

  const Axes top = make_axes(top_area, range_of(truth_top, est_top, true), range_of(truth_top, est_top, false),
                             /*equal=*/true, 1.0);
  draw_grid(img, top, "x [m] (top view)", "y [m]", font);
  draw_track(img, top, truth_top, bgr(kTruthColourBgr), std::max(3, int(std::lround(3 * s))), nullptr);
  draw_track(img, top, est_top, bgr(kEstimateColourBgr), std::max(2, int(std::lround(2 * s))),
             config.colour_by_error ? &colours : nullptr);
  draw_ends(img, top, truth_top, bgr(kTruthColourBgr), int(9 * s) + 2, false);
  draw_ends(img, top, est_top, bgr(kEstimateColourBgr), int(5 * s) + 1, true);
  draw_scale_bar(img, top, font);

  // Heights rarely span much; at least 1 m shown so noise does not look like a mountain.
  const Axes side = make_axes(side_area, range_of(truth_side, est_side, true),
                              range_of(truth_side, est_side, false), /*equal=*/false, 1.0);
  draw_grid(img, side, "distance along the true path [m] (side view)", "z [m]", font);
  draw_track(img, side, truth_side, bgr(kTruthColourBgr), std::max(3, int(std::lround(3 * s))), nullptr);
  draw_track(img, side, est_side, bgr(kEstimateColourBgr), std::max(2, int(std::lround(2 * s))),
             config.colour_by_error ? &colours : nullptr);
  draw_ends(img, side, truth_side, bgr(kTruthColourBgr), int(9 * s) + 2, false);
  draw_ends(img, side, est_side, bgr(kEstimateColourBgr), int(5 * s) + 1, true);

  bool written = false;
  try {
    written = cv::imwrite(path, img);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot write the plot: " + e.what());
  }
  if (!written) throw std::runtime_error(path + ": cannot write the plot");
}

}  // namespace thermolio::analyze
