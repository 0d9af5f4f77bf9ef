#include "common/render/Annotations.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/freetype.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace thermolio::render {

namespace {

const cv::Scalar kText(35, 35, 35), kSubtleText(110, 110, 110), kFrame(80, 80, 80), kWhite(255, 255, 255),
    kBlack(20, 20, 20);

// DejaVu Sans (Debian fonts-dejavu-core, pulled in by fontconfig) through OpenCV's FreeType module: it has
// the degree sign, the minus sign and proper kerning. Without it, OpenCV's built-in Hershey font with the
// non-ASCII characters spelled out.
constexpr const char* kFontPaths[2][2] = {
    {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"},
    {"/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf", "/usr/share/fonts/TTF/DejaVuSans-Bold.ttf"}};

class TextPainter {
 public:
  TextPainter() {
    for (int bold = 0; bold < 2; ++bold) {
      for (const char* path : kFontPaths[bold]) {
        std::error_code ec;
        if (!std::filesystem::exists(path, ec)) continue;
        try {
          auto ft = cv::freetype::createFreeType2();
          ft->loadFontData(path, 0);
          fonts_[bold] = ft;
          break;
        } catch (const cv::Exception&) {
          // Unreadable font: try the next path, else the Hershey fallback.
        }
      }
    }
    if (!fonts_[1]) fonts_[1] = fonts_[0];
  }

  // Width and height (cap height to baseline) of `text` at this font height in pixels.
  cv::Size size(const std::string& text, double height_px, bool bold = false) const {
    int baseline = 0;
    if (const auto& ft = fonts_[bold ? 1 : 0]) {
      return ft->getTextSize(text, font_px(height_px), -1, &baseline);
    }
    return cv::getTextSize(ascii(text), kHershey, hershey_scale(height_px), bold ? 2 : 1, &baseline);
  }

  // Draws `text` with its baseline starting at `origin`.
  void draw(cv::Mat& img, const std::string& text, cv::Point origin, double height_px, cv::Scalar colour,
            bool bold = false) const {
    if (const auto& ft = fonts_[bold ? 1 : 0]) {
      ft->putText(img, text, origin, font_px(height_px), colour, -1, cv::LINE_AA, true);
      return;
    }
    cv::putText(img, ascii(text), origin, kHershey, hershey_scale(height_px), colour, bold ? 2 : 1,
                cv::LINE_AA);
  }

 private:
  static constexpr int kHershey = cv::FONT_HERSHEY_SIMPLEX;
  static int font_px(double height_px) { return std::max(6, static_cast<int>(std::lround(height_px))); }
  // FONT_HERSHEY_SIMPLEX at scale 1 is ~22 px from cap to baseline; freetype's height is the em size,
  // whose capitals are ~0.73 of it.
  static double hershey_scale(double height_px) { return 0.73 * height_px / 22.0; }
  static std::string ascii(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const auto c = static_cast<unsigned char>(s[i]);
      if (c < 0x80) {
        out += s[i];
        continue;
      }
      if (s.compare(i, 2, "\u00b0") == 0) {
        out += " deg ";
        i += 1;
        continue;
      }
      if (s.compare(i, 2, "\u00b7") == 0) {
        out += "|";
        i += 1;
        continue;
      }
      if (s.compare(i, 3, "\u2212") == 0 || s.compare(i, 3, "\u2013") == 0) {
        out += "-";
        i += 2;
        continue;
      }
      if (s.compare(i, 3, "\u2009") == 0) {
        out += " ";
        i += 2;
        continue;
      }
      // Any other multi-byte character: skip its continuation bytes.
      while (i + 1 < s.size() && (static_cast<unsigned char>(s[i + 1]) & 0xC0) == 0x80) ++i;
      out += '?';
    }
    return out;
  }

  std::array<cv::Ptr<cv::freetype::FreeType2>, 2> fonts_;
};

cv::Scalar bgr(const std::array<uint8_t, 3>& rgb) { return cv::Scalar(rgb[2], rgb[1], rgb[0]); }

// 1, 2 or 5 times a power of ten, at least `raw`.
double nice_step_up(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw * (1 - 1e-9)) return m * p;
  }
  return 10 * p;
}

// 1, 2 or 5 times a power of ten, at most `raw`.
double nice_step_down(double raw) {
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * p <= raw * (1 + 1e-9)) return m * p;
  }
  return p;
}

// A temperature label with as many decimals as the tick step needs, and a real minus sign.
std::string temperature_text(double v, double step) {
  const int decimals = std::clamp(static_cast<int>(std::ceil(-std::log10(step) - 1e-9)), 0, 4);
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, std::abs(v) < 0.5 * step * 1e-6 ? 0.0 : std::abs(v));
  return (v < 0 && std::abs(v) >= 0.5 * std::pow(10.0, -decimals) ? "\u2212" : "") + std::string(buf);
}

std::string length_text(double metres) {
  char buf[32];
  if (metres >= 1) {
    std::snprintf(buf, sizeof(buf), "%g m", metres);
  } else if (metres >= 0.01) {
    std::snprintf(buf, sizeof(buf), "%g cm", metres * 100);
  } else {
    std::snprintf(buf, sizeof(buf), "%g mm", metres * 1000);
  }
  return buf;
}

int px(double v) { return static_cast<int>(std::lround(v)); }

// A translucent white plate under an annotation drawn over the 3D view, so it reads over any colour.
void plate(cv::Mat& img, cv::Rect r) {
  r &= cv::Rect(0, 0, img.cols, img.rows);
  if (r.empty()) return;
  cv::Mat roi = img(r);
  cv::addWeighted(roi, 0.25, cv::Mat(roi.size(), roi.type(), kWhite), 0.75, 0, roi);
}

void draw_header(cv::Mat& img, const Layout& layout, const Legend& legend, const TextPainter& text) {
  const double s = layout.scale;
  const int x = px(28 * s);
  int baseline = px(14 * s);
  if (!legend.title.empty()) {
    baseline += px(30 * s);
    text.draw(img, legend.title, {x, baseline}, 30 * s, kText, true);
  }
  if (!legend.info.empty()) {
    baseline += px((legend.title.empty() ? 22 : 30) * s);
    text.draw(img, legend.info, {x, baseline}, 18 * s, kSubtleText);
  }
  if (layout.header_px > 0) {
    cv::line(img, {x, layout.header_px - 1}, {img.cols - x, layout.header_px - 1}, cv::Scalar(215, 215, 215),
             1);
  }
}

std::array<int, 4> draw_colour_bar(cv::Mat& img, const Layout& layout, const Legend& legend,
                                   const TextPainter& text) {
  const double s = layout.scale;
  const int bar_w = std::max(8, px(26 * s));
  const int x0 = layout.legend_x_px + px(24 * s);
  const int arrow_h = px(16 * s);
  const int top = layout.view.y_px + px(70 * s) + arrow_h;
  const int bottom = layout.view.y_px + layout.view.height_px - px(70 * s) - arrow_h;
  const int h = std::max(16, bottom - top);
  // The gradient: the top row is the range's maximum.
  for (int y = 0; y < h; ++y) {
    const double t = 1.0 - (y + 0.5) / h;
    cv::line(img, {x0, top + y}, {x0 + bar_w - 1, top + y}, bgr(mapio::colour(legend.colormap, t)), 1);
  }
  cv::rectangle(img, cv::Rect(x0 - 1, top - 1, bar_w + 2, h + 2), kFrame, 1);
  // Voxels beyond the range are drawn in the end colours: a triangle at that end says so.
  const auto arrow = [&](bool up, double t) {
    const int base = up ? top - 3 : top + h + 2, tip = up ? base - arrow_h : base + arrow_h;
    std::vector<cv::Point> tri{{x0 - 1, base}, {x0 + bar_w, base}, {x0 + bar_w / 2, tip}};
    cv::fillConvexPoly(img, tri, bgr(mapio::colour(legend.colormap, t)), cv::LINE_AA);
    cv::polylines(img, tri, true, kFrame, 1, cv::LINE_AA);
  };
  if (legend.above_range) arrow(true, 1.0);
  if (legend.below_range) arrow(false, 0.0);
  // Unit above the bar.
  const std::string unit = "\u00b0C";
  const double unit_h = 20 * s;
  const cv::Size us = text.size(unit, unit_h, true);
  text.draw(img, unit, {x0 + bar_w / 2 - us.width / 2, top - arrow_h - px(14 * s)}, unit_h, kText, true);
  // Ticks at a 1-2-5 step giving ~6-10 labels, with the labels right of the bar.
  const double lo = legend.range.min_c, hi = legend.range.max_c, span = hi - lo;
  const double label_h = 16 * s;
  const int max_labels = std::max(2, h / std::max(1, px(label_h * 2.2)));
  const double step = nice_step_up(span / std::min(8, max_labels));
  const int tick = px(7 * s);
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) {
    const int y = top + px((hi - v) / span * h);
    cv::line(img, {x0 + bar_w, y}, {x0 + bar_w + tick, y}, kFrame, std::max(1, px(s)));
    cv::line(img, {x0, y}, {x0 + px(4 * s), y}, cv::Scalar(255, 255, 255), 1);
    const std::string label = temperature_text(v, step);
    const cv::Size ls = text.size(label, label_h);
    text.draw(img, label, {x0 + bar_w + tick + px(6 * s), y + ls.height / 2}, label_h, kText);
  }
  return {x0, top, bar_w, h};
}

std::array<int, 4> draw_scale_bar(cv::Mat& img, const Layout& layout, const ViewCamera& camera,
                                  const TextPainter& text, double& bar_m) {
  const double s = layout.scale;
  const bool perspective = camera.projection == RenderConfig::Projection::kPerspective;
  const double ppm = perspective ? camera.focal_px / camera.target_distance_m() : camera.pixels_per_m;
  bar_m = nice_step_down(0.22 * layout.view.width_px / ppm);
  const int w = std::max(4, px(bar_m * ppm));
  const int h = std::max(4, px(8 * s));
  const int x0 = layout.view.x_px + px(28 * s);
  const int y0 = layout.view.y_px + layout.view.height_px - px((perspective ? 44 : 30) * s) - h;
  const std::string label = length_text(bar_m);
  const double label_h = 18 * s;
  const cv::Size ls = text.size(label, label_h, true);
  char note[96] = "";
  if (perspective) {
    std::snprintf(note, sizeof(note), "at the view centre, %.1f m from the eye (perspective)",
                  camera.target_distance_m());
  }
  const double note_h = 14 * s;
  const int note_w = perspective ? text.size(note, note_h).width : 0;
  const int pad = px(10 * s);
  plate(img, cv::Rect(x0 - pad, y0 - ls.height - px(8 * s) - pad, std::max({w, note_w, ls.width}) + 2 * pad,
                      ls.height + px(8 * s) + h + (perspective ? px(20 * s) : 0) + 2 * pad));
  // Four alternating segments, as on a map.
  for (int k = 0; k < 4; ++k) {
    const int a = x0 + w * k / 4, b = x0 + w * (k + 1) / 4;
    cv::rectangle(img, cv::Rect(a, y0, b - a, h), k % 2 == 0 ? kBlack : kWhite, cv::FILLED);
  }
  cv::rectangle(img, cv::Rect(x0, y0, w, h), kBlack, 1);
  text.draw(img, label, {x0 + w / 2 - ls.width / 2, y0 - px(8 * s)}, label_h, kText, true);
  if (perspective) text.draw(img, note, {x0, y0 + h + px(20 * s)}, note_h, kSubtleText);
  return {x0, y0, w, h};
}

// World x, y, z as seen from the camera (directions only), nearest axis drawn last.
void draw_axes(cv::Mat& img, const Layout& layout, const ViewCamera& camera, const TextPainter& text) {
  const double s = layout.scale;
  // Kept inside the strip at the bottom of the view the camera fit leaves free (Layout::fit).
  const double len = 26 * s;
  const cv::Point centre(layout.view.x_px + layout.view.width_px - px(50 * s),
                         layout.view.y_px + layout.view.height_px - px(42 * s));
  struct Axis {
    Eigen::Vector3f dir_cam;
    cv::Scalar colour;
    const char* name;
  };
  std::array<Axis, 3> axes{{{camera.R_cam_world.col(0), cv::Scalar(40, 40, 210), "x"},
                            {camera.R_cam_world.col(1), cv::Scalar(40, 150, 40), "y"},
                            {camera.R_cam_world.col(2), cv::Scalar(200, 90, 30), "z"}}};
  const int half = px(len + 16 * s);
  plate(img, cv::Rect(centre.x - half, centre.y - half, 2 * half, 2 * half));
  std::sort(axes.begin(), axes.end(),
            [](const Axis& a, const Axis& b) { return a.dir_cam.z() > b.dir_cam.z(); });
  for (const Axis& a : axes) {
    const cv::Point tip(centre.x + px(len * a.dir_cam.x()), centre.y + px(len * a.dir_cam.y()));
    cv::arrowedLine(img, centre, tip, a.colour, std::max(1, px(2 * s)), cv::LINE_AA, 0, 0.18);
    const double label_h = 15 * s;
    const cv::Size ls = text.size(a.name, label_h, true);
    const cv::Point at(centre.x + px((len + 9 * s) * a.dir_cam.x()) - ls.width / 2,
                       centre.y + px((len + 9 * s) * a.dir_cam.y()) + ls.height / 2);
    text.draw(img, a.name, at, label_h, a.colour, true);
  }
}

}  // namespace

Layout make_layout(const RenderConfig& config) {
  Layout l;
  l.scale = std::clamp(std::min(config.width_px / 1600.0, config.height_px / 1000.0), 0.35, 4.0);
  const double s = l.scale;
  int header = 0;
  if (!config.title.empty()) header += px(30 * s) + px(14 * s);
  if (config.show_info)
    header += px((config.title.empty() ? 22 : 30) * s) + (config.title.empty() ? px(14 * s) : 0);
  if (header > 0) header += px(16 * s);
  l.header_px = std::min(header, config.height_px / 3);
  const int legend_w = std::min(px(150 * s), config.width_px / 3);
  l.legend_x_px = config.width_px - legend_w;
  l.view = {0, l.header_px, l.legend_x_px, config.height_px - l.header_px};
  const int strip = std::min(px(80 * s), l.view.height_px / 4);
  l.fit = {0, 0, l.view.width_px, l.view.height_px - strip};
  return l;
}

AnnotationRects draw_annotations(cv::Mat& bgr_image, const Layout& layout, const Legend& legend,
                                 const ViewCamera& camera) {
  const TextPainter text;
  AnnotationRects rects;
  draw_header(bgr_image, layout, legend, text);
  rects.colour_bar = draw_colour_bar(bgr_image, layout, legend, text);
  rects.scale_bar = draw_scale_bar(bgr_image, layout, camera, text, rects.scale_bar_m);
  draw_axes(bgr_image, layout, camera, text);
  return rects;
}

}  // namespace thermolio::render
