#include "clients/analyze/report/TemperatureHistogram.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

#include "clients/analyze/report/HtmlWriter.hpp"
#include "clients/analyze/report/PlotText.hpp"
#include "clients/analyze/report/TemperatureStats.hpp"

namespace thermolio::analyze::report {

namespace {

const cv::Scalar kPlotBackground(255, 255, 255), kPlotGrid(225, 225, 225), kPlotAxis(90, 90, 90);

// 1, 2 or 5 times a power of ten, at least `raw`: steps a reader can count in.
double round_step(double raw) {
  if (!(raw > 0)) return 1.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw * (1 - 1e-9)) return m * p;
  return 10.0 * p;
}

// A number with the decimals its step needs and a real minus sign.
std::string tick_text(double v, double step) {
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 3);
  const double shown = std::abs(v) < 0.5 * step * 1e-6 ? 0.0 : v;
  return (shown < 0 ? "\u2212" : "") + printf_string("%.*f", decimals, std::abs(shown));
}

}  // namespace

void write_temperature_histogram(const std::string& png_path, std::span<const float> temperatures_c,
                                 const mapio::TemperatureRange& range, const std::string& title,
                                 const HistogramConfig& config) {
  if (!std::isfinite(range.min_c) || !std::isfinite(range.max_c) || !(range.max_c > range.min_c))
    throw std::invalid_argument(png_path + ": histogram range " + printf_string("%g .. %g", range.min_c, range.max_c) +
                                " is not an increasing finite range");
  const int bins = config.bins;
  std::vector<std::size_t> counts(static_cast<std::size_t>(bins), 0);
  std::size_t below = 0, above = 0, total = 0;
  const double bin_c = (range.max_c - range.min_c) / bins;
  for (const float t : temperatures_c) {
    if (!std::isfinite(t)) continue;
    ++total;
    if (t < range.min_c) {
      ++below;
    } else if (t > range.max_c) {
      ++above;
    } else {
      const int b = std::min(bins - 1, static_cast<int>((t - range.min_c) / bin_c));
      ++counts[static_cast<std::size_t>(b)];
    }
  }
  const TemperatureStats stats = temperature_stats(temperatures_c);

  const int W = config.width_px, H = config.height_px;
  const double font = config.font_px, title_font = 1.3 * config.font_px;
  const auto px = [](double v) { return static_cast<int>(std::lround(v)); };
  cv::Mat img(H, W, CV_8UC3, kPlotBackground);
  const PlotText text;
  // Bands from the top: title, info line, the y axis' label, then the plot; tick labels and the x label below.
  int baseline = px(1.7 * font);
  text.draw(img, title, px(0.5 * font), baseline, title_font, 30, 30, 30, true);
  if (config.show_info) {
    const std::string info =
        total == 0 ? std::string("no temperatures")
                   : printf_string("%zu voxels   \u00b7   mean %.2f \u00b0C   \u00b7   5th\u201395th percentile %.2f "
                                   "\u2013 %.2f \u00b0C   \u00b7   %.2f \u2013 %.2f \u00b0C overall",
                                   total, stats.mean_c, stats.p5_c, stats.p95_c, stats.min_c, stats.max_c);
    baseline += px(1.5 * font);
    text.draw(img, info, px(0.5 * font), baseline, 0.9 * font, 100, 100, 100);
  }
  const int left = px(4.6 * font), right = px(1.4 * font);
  const int top = baseline + px(3.0 * font), bottom = px(3.8 * font);
  const cv::Rect area(left, top, std::max(10, W - left - right), std::max(10, H - top - bottom));
  const double s = font / 17.0;
  const std::size_t peak = std::max<std::size_t>(1, *std::max_element(counts.begin(), counts.end()));
  const double peak_pct = total ? 100.0 * static_cast<double>(peak) / static_cast<double>(total) : 1.0;
  const double y_step = round_step(peak_pct / 5);
  const double y_max = std::ceil(peak_pct / y_step * 1.05) * y_step;
  const auto x_px = [&](double t) { return area.x + (t - range.min_c) / (range.max_c - range.min_c) * area.width; };
  const auto y_px = [&](double pct) { return area.y + area.height - pct / y_max * area.height; };
  // Grid and tick labels.
  for (double v = 0; v <= y_max + 1e-9; v += y_step) {
    const int y = static_cast<int>(std::lround(y_px(v)));
    cv::line(img, {area.x, y}, {area.x + area.width, y}, kPlotGrid, 1);
    const std::string t = tick_text(v, y_step);
    const TextBox b = text.size(t, font);
    text.draw(img, t, area.x - b.width_px - px(0.5 * font), y + b.height_px / 2, font, 30, 30, 30);
  }
  const double x_step = round_step((range.max_c - range.min_c) / 10);
  for (double v = std::ceil(range.min_c / x_step) * x_step; v <= range.max_c + 1e-9; v += x_step) {
    const int x = static_cast<int>(std::lround(x_px(v)));
    cv::line(img, {x, area.y + area.height}, {x, area.y + area.height + px(0.35 * font)}, kPlotAxis, 1);
    const std::string t = tick_text(v, x_step);
    const TextBox b = text.size(t, font);
    text.draw(img, t, x - b.width_px / 2, area.y + area.height + px(1.6 * font), font, 30, 30, 30);
  }
  const std::string x_label = "temperature, \u00b0C", y_label = "% of voxels";
  text.draw(img, x_label, area.x + (area.width - text.size(x_label, font).width_px) / 2, H - px(0.7 * font), font,
            30, 30, 30);
  text.draw(img, y_label, px(0.5 * font), area.y - px(1.6 * font), font, 30, 30, 30);
  // Bars in the palette's colour at their centre temperature, outlined so pale bars still show.
  for (int b = 0; b < bins; ++b) {
    const std::size_t n = counts[static_cast<std::size_t>(b)];
    if (n == 0) continue;
    const double pct = 100.0 * static_cast<double>(n) / static_cast<double>(total);
    const int x0 = static_cast<int>(std::lround(x_px(range.min_c + b * bin_c)));
    const int x1 = static_cast<int>(std::lround(x_px(range.min_c + (b + 1) * bin_c)));
    const int y0 = static_cast<int>(std::lround(y_px(pct)));
    const auto rgb = mapio::colour(config.colormap, (b + 0.5) / bins);
    const cv::Rect bar(x0, y0, std::max(1, x1 - x0), std::max(1, area.y + area.height - y0));
    cv::rectangle(img, bar, cv::Scalar(rgb[2], rgb[1], rgb[0]), cv::FILLED);
    cv::rectangle(img, bar, cv::Scalar(120, 120, 120), 1);
  }
  cv::rectangle(img, area, kPlotAxis, 1);
  // Mean (solid) and the 5th / 95th percentiles (thin), where they fall inside the range; the mean's label above
  // the plot, the percentiles' just inside its top, each kept clear of the one before.
  std::vector<cv::Rect> labels;
  const auto mark = [&](double t, int thickness, const std::string& label, bool over) {
    if (!(t >= range.min_c && t <= range.max_c)) return;
    const int x = px(x_px(t));
    cv::line(img, {x, area.y}, {x, area.y + area.height}, cv::Scalar(200, 110, 20), thickness, cv::LINE_AA);
    const TextBox b = text.size(label, 0.85 * font);
    cv::Rect box(std::clamp(x - b.width_px / 2, area.x + 2, area.x + area.width - b.width_px - 2),
                 over ? area.y - px(0.35 * font) - b.height_px : area.y + px(0.4 * font), b.width_px, b.height_px);
    for (const cv::Rect& o : labels)
      if ((o & box).area() > 0) box.y = o.y + o.height + px(0.3 * font);
    labels.push_back(box);
    text.draw(img, label, box.x, box.y + box.height, 0.85 * font, 200, 110, 20);
  };
  if (total > 0) {
    mark(stats.mean_c, std::max(2, px(2 * s)), "mean", true);
    mark(stats.p5_c, 1, "p5", false);
    mark(stats.p95_c, 1, "p95", false);
  }
  if (below + above > 0) {
    // On the y label's line, right-aligned: the band with room to spare in a small plot.
    const std::string beyond = printf_string("%zu below, %zu above the range", below, above);
    const TextBox b = text.size(beyond, 0.8 * font);
    text.draw(img, beyond, area.x + area.width - b.width_px, area.y - px(1.6 * font), 0.8 * font, 100, 100, 100);
  }
  bool ok = false;
  try {
    ok = cv::imwrite(png_path, img);
  } catch (const cv::Exception& e) {
    throw std::runtime_error(png_path + ": cannot write PNG: " + e.what());
  }
  if (!ok) throw std::runtime_error(png_path + ": cannot write PNG");
}

}  // namespace thermolio::analyze::report
