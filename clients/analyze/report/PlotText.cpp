#include "clients/analyze/report/PlotText.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/freetype.hpp>
#include <opencv2/imgproc.hpp>

namespace thermolio::analyze::report {

namespace {

constexpr const char* kDejaVuPaths[2][2] = {
    {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"},
    {"/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf", "/usr/share/fonts/TTF/DejaVuSans-Bold.ttf"}};

// Hershey has ASCII only: the few non-ASCII signs the report writes, spelled out.
std::string ascii_only(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      out += s[i];
    } else if (s.compare(i, 2, "\u00b0") == 0) {
      out += " deg ";
      ++i;
    } else if (s.compare(i, 3, "\u2212") == 0 || s.compare(i, 3, "\u2013") == 0) {
      out += '-';
      i += 2;
    } else {
      while (i + 1 < s.size() && (static_cast<unsigned char>(s[i + 1]) & 0xC0) == 0x80) ++i;
      out += '?';
    }
  }
  return out;
}

// FONT_HERSHEY_SIMPLEX at scale 1 is ~22 px from cap to baseline; a FreeType height is the em, whose capitals
// are ~0.73 of it.
double hershey_scale(double height_px) { return 0.73 * height_px / 22.0; }
int em_px(double height_px) { return std::max(6, static_cast<int>(std::lround(height_px))); }

}  // namespace

struct PlotText::Fonts {
  std::array<cv::Ptr<cv::freetype::FreeType2>, 2> face;
};

PlotText::PlotText() : fonts_(std::make_unique<Fonts>()) {
  for (int bold = 0; bold < 2; ++bold) {
    for (const char* path : kDejaVuPaths[bold]) {
      std::error_code ec;
      if (!std::filesystem::exists(path, ec)) continue;
      try {
        auto ft = cv::freetype::createFreeType2();
        ft->loadFontData(path, 0);
        fonts_->face[static_cast<std::size_t>(bold)] = ft;
        break;
      } catch (const cv::Exception&) {
        // An unreadable font file: the next path, else Hershey.
      }
    }
  }
  if (!fonts_->face[1]) fonts_->face[1] = fonts_->face[0];
}

PlotText::~PlotText() = default;

TextBox PlotText::size(const std::string& text, double height_px, bool bold) const {
  int baseline = 0;
  cv::Size s;
  if (const auto& ft = fonts_->face[bold ? 1 : 0]) {
    s = ft->getTextSize(text, em_px(height_px), -1, &baseline);
  } else {
    s = cv::getTextSize(ascii_only(text), cv::FONT_HERSHEY_SIMPLEX, hershey_scale(height_px), bold ? 2 : 1, &baseline);
  }
  return {s.width, s.height};
}

void PlotText::draw(cv::Mat& image, const std::string& text, int x_px, int y_px, double height_px, int b, int g,
                    int r, bool bold) const {
  const cv::Scalar colour(b, g, r);
  if (const auto& ft = fonts_->face[bold ? 1 : 0]) {
    ft->putText(image, text, {x_px, y_px}, em_px(height_px), colour, -1, cv::LINE_AA, true);
    return;
  }
  cv::putText(image, ascii_only(text), {x_px, y_px}, cv::FONT_HERSHEY_SIMPLEX, hershey_scale(height_px), colour,
              bold ? 2 : 1, cv::LINE_AA);
}

}  // namespace thermolio::analyze::report
