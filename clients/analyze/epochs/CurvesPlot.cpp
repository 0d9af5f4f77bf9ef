#include "clients/analyze/epochs/CurvesPlot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace thermolio::analyze::epochs {

namespace {

const cv::Scalar kPlotBackground(255, 255, 255), kPlotGrid(225, 225, 225), kPlotAxis(90, 90, 90),
    kPlotText(30, 30, 30), kEpochLine(190, 190, 190);
constexpr int kPlotFont = cv::FONT_HERSHEY_SIMPLEX;

// B, G, R per class (SurfaceClass order), distinct on white; "all" is near black.
constexpr std::array<std::array<uint8_t, 3>, segment::kSurfaceClassCount> kClassColoursBgr{{
    {140, 140, 140},  // other
    {40, 110, 160},   // ground: brown
    {150, 80, 150},   // deck: purple
    {30, 60, 220},    // wall: red
    {200, 130, 30},   // column: blue
    {30, 150, 60},    // stair: green
    {20, 170, 200},   // ramp: olive yellow
    {200, 190, 20},   // window: teal
    {180, 40, 110},   // railing: violet
    {20, 120, 240},   // canopy: orange
}};
constexpr std::array<uint8_t, 3> kAllColourBgr{40, 40, 40};

cv::Scalar scalar_of(const std::array<uint8_t, 3>& c) { return cv::Scalar(c[0], c[1], c[2]); }

// 1, 2 or 5 times a power of ten: grid steps a reader can count in.
double grid_step(double raw) {
  if (!(raw > 0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

// Hours on a clock's steps: a quarter, half an hour, 1, 2, 3, 4, 6, 12 h.
double hour_step(double span_h) {
  for (double step : {0.25, 0.5, 1.0, 2.0, 3.0, 4.0, 6.0})
    if (span_h / step <= 7) return step;
  return 12.0;
}

std::string clock_text(double h) {
  const long minutes = std::lround(h * 60.0);
  char buf[16];
  std::snprintf(buf, sizeof buf, "%02ld:%02ld", (minutes / 60) % 24, minutes % 60);
  return buf;
}

std::string tick_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", std::abs(v) < 1e-9 ? 0.0 : v);
  return buf;
}

void plot_text(cv::Mat& img, const std::string& text, cv::Point at, double scale,
               cv::Scalar colour = kPlotText, int thickness = 1) {
  cv::putText(img, text, at, kPlotFont, scale, colour, thickness, cv::LINE_AA);
}

cv::Size plot_text_size(const std::string& text, double scale, int thickness = 1) {
  int baseline = 0;
  return cv::getTextSize(text, kPlotFont, scale, thickness, &baseline);
}

struct Span {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void include(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(hi >= lo); }
  // Widened by 5 % each side and to at least min_span around its middle.
  Span padded(double min_span) const {
    Span s = *this;
    const double pad = std::max(0.05 * (hi - lo), 0.5 * std::max(0.0, min_span - (hi - lo)));
    s.lo -= pad;
    s.hi += pad;
    return s;
  }
};

// Time of day (h) and degC to pixels in one panel's plotting area.
struct PanelAxes {
  cv::Rect area;
  Span t_h, y_c;
  cv::Point2d to_px(double t, double y) const {
    return {area.x + (t - t_h.lo) / (t_h.hi - t_h.lo) * area.width,
            area.y + area.height - (y - y_c.lo) / (y_c.hi - y_c.lo) * area.height};
  }
};

cv::Point sub_px(const cv::Point2d& p) {  // 4 fractional bits, for the LINE_AA drawing calls' `shift`
  return {static_cast<int>(std::lround(p.x * 16)), static_cast<int>(std::lround(p.y * 16))};
}

void draw_panel_grid(cv::Mat& img, const PanelAxes& a, const std::vector<double>& epoch_times_h,
                     double font) {
  const double step_t = hour_step(a.t_h.hi - a.t_h.lo), step_y = grid_step((a.y_c.hi - a.y_c.lo) / 5);
  for (double t = std::ceil(a.t_h.lo / step_t) * step_t; t <= a.t_h.hi; t += step_t) {
    const int px = static_cast<int>(std::lround(a.to_px(t, 0).x));
    cv::line(img, {px, a.area.y}, {px, a.area.y + a.area.height}, kPlotGrid, 1);
    const std::string s = clock_text(t);
    plot_text(img, s,
              {px - plot_text_size(s, font).width / 2, a.area.y + a.area.height + int(20 * font / 0.45)},
              font);
  }
  for (double y = std::ceil(a.y_c.lo / step_y) * step_y; y <= a.y_c.hi; y += step_y) {
    const int py = static_cast<int>(std::lround(a.to_px(a.t_h.lo, y).y));
    cv::line(img, {a.area.x, py}, {a.area.x + a.area.width, py}, kPlotGrid, 1);
    const std::string s = tick_text(y);
    plot_text(img, s, {a.area.x - plot_text_size(s, font).width - 6, py + plot_text_size(s, font).height / 2},
              font);
  }
  for (const double t : epoch_times_h) {  // the epochs: dashed verticals
    const int px = static_cast<int>(std::lround(a.to_px(t, 0).x));
    for (int y = a.area.y; y < a.area.y + a.area.height; y += 8)
      cv::line(img, {px, y}, {px, std::min(y + 4, a.area.y + a.area.height)}, kEpochLine, 1);
  }
  cv::rectangle(img, a.area, kPlotAxis, 1);
}

// A translucent band between lo and hi over the epochs where both are finite.
void draw_band(cv::Mat& img, const PanelAxes& a, const std::vector<double>& t_h,
               const std::vector<double>& lo, const std::vector<double>& hi, cv::Scalar colour,
               double opacity) {
  std::vector<cv::Point> upper, lower;
  for (std::size_t e = 0; e < t_h.size(); ++e) {
    if (!std::isfinite(lo[e]) || !std::isfinite(hi[e])) continue;
    upper.push_back(sub_px(a.to_px(t_h[e], hi[e])));
    lower.push_back(sub_px(a.to_px(t_h[e], lo[e])));
  }
  if (upper.size() < 2) return;
  std::vector<cv::Point> polygon(upper);
  polygon.insert(polygon.end(), lower.rbegin(), lower.rend());
  cv::Mat overlay = img.clone();
  cv::fillPoly(overlay, std::vector<std::vector<cv::Point>>{polygon}, colour, cv::LINE_AA, 4);
  cv::Mat view = img(a.area), over = overlay(a.area);
  cv::addWeighted(over, opacity, view, 1.0 - opacity, 0.0, view);
}

void draw_mean_line(cv::Mat& img, const PanelAxes& a, const std::vector<double>& t_h,
                    const std::vector<double>& mean, cv::Scalar colour, double s, bool label_values,
                    double font) {
  std::vector<cv::Point> line;
  for (std::size_t e = 0; e < t_h.size(); ++e)
    if (std::isfinite(mean[e])) line.push_back(sub_px(a.to_px(t_h[e], mean[e])));
  cv::Mat view = img(a.area);
  const cv::Point origin(a.area.x * 16, a.area.y * 16);
  std::vector<cv::Point> local;
  for (const cv::Point& p : line) local.push_back(p - origin);
  if (local.size() >= 2)
    cv::polylines(view, local, false, colour, std::max(2, int(std::lround(2 * s))), cv::LINE_AA, 4);
  for (const cv::Point& p : local)
    cv::circle(view, p, std::max(3, int(std::lround(5 * s))) * 16, colour, cv::FILLED, cv::LINE_AA, 4);
  if (!label_values) return;
  for (std::size_t e = 0; e < t_h.size(); ++e) {
    if (!std::isfinite(mean[e])) continue;
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", mean[e]);
    const cv::Point2d p = a.to_px(t_h[e], mean[e]);
    const cv::Size ts = plot_text_size(text, font);
    const int x = std::clamp(int(p.x) - ts.width / 2, a.area.x + 2, a.area.x + a.area.width - ts.width - 2);
    const int y = int(p.y) - int(10 * s) < a.area.y + ts.height + 2 ? int(p.y) + ts.height + int(10 * s)
                                                                    : int(p.y) - int(10 * s);
    plot_text(img, text, {x, y}, font, colour);
  }
}

std::vector<double> field_of(const ClassCurve& c, double ValueSummary::*field) {
  std::vector<double> out;
  for (const ValueSummary& v : c.temperature_c) out.push_back(v.count ? v.*field : std::nan(""));
  return out;
}

}  // namespace

std::array<uint8_t, 3> curve_colour_bgr(const std::optional<segment::SurfaceClass>& surface_class) {
  return surface_class ? kClassColoursBgr[static_cast<std::size_t>(*surface_class)] : kAllColourBgr;
}

void write_curves_plot(const std::string& path, const CurvesPlotInput& input,
                       const CurvesPlotConfig& config) {
  try {
    config::validate_keys(config, "curves");
  } catch (const config::KeyRefused& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  if (input.curves == nullptr || input.curves->curves.empty())
    throw std::invalid_argument(path + ": nothing to plot (no curves)");
  const std::vector<ClassCurve>& curves = input.curves->curves;
  const std::size_t epochs = input.time_of_day_h.size();
  if (epochs == 0 || input.epoch_names.size() != epochs)
    throw std::invalid_argument(path + ": " + std::to_string(input.epoch_names.size()) + " epoch names for " +
                                std::to_string(epochs) + " times");
  for (const ClassCurve& c : curves)
    if (c.temperature_c.size() != epochs)
      throw std::invalid_argument(path + ": the " + std::string(class_label(c.surface_class)) +
                                  " curve has " + std::to_string(c.temperature_c.size()) + " epochs, want " +
                                  std::to_string(epochs));

  const int W = config.width_px;
  const double s = W / 1600.0;
  const double font = 0.45 * s, title_font = 0.8 * s;
  const int panels = static_cast<int>(curves.size()) + 1;
  const int columns = std::min(config.columns, panels), rows = (panels + columns - 1) / columns;
  const int header_h = int(84 * s), panel_h = config.panel_height_px;
  const int H = header_h + rows * panel_h + int(10 * s);
  cv::Mat img(H, W, CV_8UC3, kPlotBackground);

  // Title: what, how many cells, which epochs.
  const EpochCurves& ec = *input.curves;
  std::string title =
      (config.label.empty() ? "" : config.label + " - ") + "temperature per component over the day, degC";
  char sub[512];
  std::snprintf(sub, sizeof sub,
                "%zu epochs, %s, %.0f cm cells; line: mean, dark band: 5-95 %%, light band: min-max", epochs,
                ec.common_to_all ? (std::to_string(ec.cells) + " cells seen in every epoch").c_str()
                                 : "no cell seen in every epoch: each epoch's own cells",
                100 * input.cell_size_m);
  const int title_thickness = std::max(1, int(std::lround(2 * s)));
  plot_text(img, title, {int(20 * s), int(32 * s)}, title_font, kPlotText, title_thickness);
  plot_text(img, sub, {int(20 * s), int(60 * s)}, font);

  std::vector<double> times = input.time_of_day_h;
  Span t_span;
  for (const double t : times) t_span.include(t);
  const double t_pad = std::max(0.5, 0.08 * (t_span.hi - t_span.lo));
  const Span t_axis{t_span.lo - t_pad, t_span.hi + t_pad};

  const int cell_w = W / columns;
  const auto panel_rect = [&](int i, int legend_w) {
    const int col = i % columns, row = i / columns;
    const int x0 = col * cell_w, y0 = header_h + row * panel_h;
    const int left = int(62 * s), right = int(18 * s) + legend_w, top = int(34 * s), bottom = int(44 * s);
    return cv::Rect(x0 + left, y0 + top, cell_w - left - right, panel_h - top - bottom);
  };
  const auto panel_title = [&](const cv::Rect& area, const std::string& text, cv::Scalar colour) {
    plot_text(img, text, {area.x, area.y - int(10 * s)}, 1.15 * font, colour,
              std::max(1, int(std::lround(1.5 * s))));
  };

  // Panel 0: every curve's mean together, with a legend on its right.
  {
    const int legend_w = int(120 * s);
    Span y;
    for (const ClassCurve& c : curves)
      for (const ValueSummary& v : c.temperature_c)
        if (v.count) y.include(v.mean);
    if (y.empty()) y = {0, 1};
    const PanelAxes a{panel_rect(0, legend_w), t_axis, y.padded(1.0)};
    draw_panel_grid(img, a, times, font);
    panel_title(a.area, "means of every class", kPlotText);
    for (std::size_t e = 0; e < epochs; ++e) {  // the epochs' names along the top, staggered when close
      const int px = int(std::lround(a.to_px(times[e], 0).x));
      const std::string& name = input.epoch_names[e];
      const int w = plot_text_size(name, 0.85 * font).width;
      const int x = std::clamp(px - w / 2, a.area.x + 2, a.area.x + a.area.width - w - 2);
      plot_text(img, name, {x, a.area.y + int((16 + 14 * double(e % 2)) * s)}, 0.85 * font, kPlotAxis);
    }
    for (const ClassCurve& c : curves)
      draw_mean_line(img, a, times, field_of(c, &ValueSummary::mean),
                     scalar_of(curve_colour_bgr(c.surface_class)), s, false, font);
    int ly = a.area.y + int(8 * s);
    const int lx = a.area.x + a.area.width + int(14 * s);
    for (const ClassCurve& c : curves) {
      const cv::Scalar colour = scalar_of(curve_colour_bgr(c.surface_class));
      cv::line(img, {lx, ly}, {lx + int(26 * s), ly}, colour, std::max(2, int(std::lround(3 * s))),
               cv::LINE_AA);
      plot_text(img, std::string(class_label(c.surface_class)), {lx + int(34 * s), ly + int(5 * s)}, font);
      ly += int(22 * s);
    }
  }

  // One panel per curve: bands and the mean with its values.
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const ClassCurve& c = curves[k];
    const std::vector<double> mean = field_of(c, &ValueSummary::mean), lo = field_of(c, &ValueSummary::min),
                              hi = field_of(c, &ValueSummary::max), p5 = field_of(c, &ValueSummary::p5),
                              p95 = field_of(c, &ValueSummary::p95);
    Span y;
    for (std::size_t e = 0; e < epochs; ++e) {
      y.include(lo[e]);
      y.include(hi[e]);
    }
    if (y.empty()) y = {0, 1};
    const PanelAxes a{panel_rect(int(k) + 1, 0), t_axis, y.padded(1.0)};
    draw_panel_grid(img, a, times, font);
    const cv::Scalar colour = scalar_of(curve_colour_bgr(c.surface_class));
    std::size_t cells = 0;
    for (const ValueSummary& v : c.temperature_c) cells = std::max(cells, v.count);
    panel_title(a.area, std::string(class_label(c.surface_class)) + " (" + std::to_string(cells) + " cells)",
                colour);
    draw_band(img, a, times, lo, hi, colour, 0.15);
    draw_band(img, a, times, p5, p95, colour, 0.35);
    draw_mean_line(img, a, times, mean, colour, s, true, font);
  }

  bool written = false;
  try {
    written = cv::imwrite(path, img);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot write the plot: " + e.what());
  }
  if (!written) throw std::runtime_error(path + ": cannot write the plot");
}

}  // namespace thermolio::analyze::epochs
