#pragma once
// Text on the report's OpenCV images (histograms, the numbered marks on renderings) in the renderer's font:
// DejaVu Sans through OpenCV's FreeType module (Debian fonts-dejavu-core), which has the degree and minus
// signs; OpenCV's Hershey font when it is missing. (common/render keeps its own painter private; this is the
// report's.) cv::Mat is only declared here.
#include <memory>
#include <string>

namespace cv {
class Mat;
}

namespace thermolio::analyze::report {

struct TextBox {
  int width_px = 0, height_px = 0;  // height: cap height to baseline
};

class PlotText {
 public:
  PlotText();
  ~PlotText();
  PlotText(const PlotText&) = delete;
  PlotText& operator=(const PlotText&) = delete;

  TextBox size(const std::string& text, double height_px, bool bold = false) const;
  // Draws `text` (UTF-8) with its baseline starting at (x_px, y_px); colour as B, G, R.
  void draw(cv::Mat& image, const std::string& text, int x_px, int y_px, double height_px, int b, int g, int r,
            bool bold = false) const;

 private:
  struct Fonts;
  std::unique_ptr<Fonts> fonts_;
};

}  // namespace thermolio::analyze::report
