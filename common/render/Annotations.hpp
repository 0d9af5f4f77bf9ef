#pragma once
// The 2D parts of a rendering around and over the 3D view: title and info line, °C colour bar with ticks,
// scale bar in metres, axes triad; and the layout that places them. The renderer's, and the report's thermal
// frame crops (clients/analyze/report/ReportViews.cpp) wear the same legend (cv::Mat is only declared here:
// OpenCV stays in the .cpp files).
#include <array>
#include <string>

#include "common/mapio/Colormap.hpp"
#include "common/render/RenderConfig.hpp"
#include "common/render/ViewCamera.hpp"

namespace cv {
class Mat;
}

namespace thermolio::render {

struct Layout {
  Viewport view;  // the 3D view, image pixels
  // The part of the view the automatic camera fits the cloud into, in view pixels: the view without a
  // strip at the bottom, so the scale bar and axes rarely cover the model.
  Viewport fit;
  int header_px = 0;    // height of the title band above the view
  int legend_x_px = 0;  // left edge of the colour bar column (right of the view)
  double scale = 1;     // sizes are designed for 1600 x 1000 and scaled by this
};

Layout make_layout(const RenderConfig& config);

struct Legend {
  std::string title, info;
  mapio::Colormap colormap = mapio::Colormap::kIron;
  mapio::TemperatureRange range;
  bool above_range = false, below_range = false;  // voxels outside the range: arrows at the bar's ends
};

struct AnnotationRects {
  std::array<int, 4> colour_bar{}, scale_bar{};  // x, y, width, height in image pixels
  double scale_bar_m = 0;
};

// Draws the annotations on `bgr_image` (CV_8UC3, the whole image, the view already rendered).
AnnotationRects draw_annotations(cv::Mat& bgr_image, const Layout& layout, const Legend& legend,
                                 const ViewCamera& camera);

}  // namespace thermolio::render
