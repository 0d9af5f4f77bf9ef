#include "common/calib/intrinsic/CoverageMap.hpp"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace thermolio::calib {

void validate(const CoverageMapConfig& c, const std::string& where) { config::validate_keys(c, where); }

namespace {

// The outline through the outer ring of inner corners: first row, last column, last row back, first column
// up.
std::vector<cv::Point> outline(const std::vector<cv::Point2f>& corners, const ChessboardGeometry& g) {
  const int cols = g.inner_corners_cols, rows = g.inner_corners_rows;
  auto at = [&](int r, int c) { return corners[static_cast<std::size_t>(r * cols + c)]; };
  std::vector<cv::Point> ring;
  auto add = [&](cv::Point2f p) { ring.emplace_back(cvRound(p.x), cvRound(p.y)); };
  for (int c = 0; c < cols; ++c) add(at(0, c));
  for (int r = 1; r < rows; ++r) add(at(r, cols - 1));
  for (int c = cols - 2; c >= 0; --c) add(at(rows - 1, c));
  for (int r = rows - 2; r > 0; --r) add(at(r, 0));
  return ring;
}

}  // namespace

Coverage image_coverage(const std::vector<CoverageView>& views, const ChessboardGeometry& geometry,
                        cv::Size image_size, const CoverageMapConfig& config) {
  validate(config);
  validate(geometry);
  if (image_size.width <= 0 || image_size.height <= 0) {
    throw std::invalid_argument("image_coverage: image size is not positive");
  }
  for (std::size_t i = 0; i < views.size(); ++i) {
    if (views[i].corners.size() != static_cast<std::size_t>(geometry.corner_count())) {
      throw std::invalid_argument("image_coverage: view " + std::to_string(i) + " has " +
                                  std::to_string(views[i].corners.size()) + " corners, expected " +
                                  std::to_string(geometry.corner_count()));
    }
  }
  Coverage coverage;
  cv::Mat1w overlap(image_size, 0);
  std::vector<int> cells(static_cast<std::size_t>(config.cells_x * config.cells_y), 0);
  for (const CoverageView& view : views) {
    if (view.rejected) continue;
    cv::Mat1b mask(image_size, 0);
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{outline(view.corners, geometry)}, cv::Scalar(1));
    cv::add(overlap, mask, overlap, cv::noArray(), CV_16U);
    for (const cv::Point2f& p : view.corners) {
      const int cx =
          std::clamp(static_cast<int>(p.x / image_size.width * config.cells_x), 0, config.cells_x - 1);
      const int cy =
          std::clamp(static_cast<int>(p.y / image_size.height * config.cells_y), 0, config.cells_y - 1);
      ++cells[static_cast<std::size_t>(cy * config.cells_x + cx)];
    }
  }
  double max_overlap = 0;
  cv::minMaxLoc(overlap, nullptr, &max_overlap);
  coverage.max_overlap = static_cast<int>(max_overlap);
  coverage.area_fraction = static_cast<double>(cv::countNonZero(overlap)) / image_size.area();
  coverage.cell_fraction =
      static_cast<double>(std::count_if(cells.begin(), cells.end(), [](int n) { return n > 0; })) /
      cells.size();

  // Shading: dark where no board was, brighter with more overlapping boards (a perceptual colour map).
  cv::Mat1b level;
  overlap.convertTo(level, CV_8U, max_overlap > 0 ? 200.0 / max_overlap : 0.0, 0.0);
  cv::Mat shaded;
  cv::applyColorMap(level, shaded, cv::COLORMAP_VIRIDIS);
  shaded.setTo(cv::Scalar(30, 30, 30), overlap == 0);
  for (int i = 1; i < config.cells_x; ++i) {
    const int x = i * image_size.width / config.cells_x;
    cv::line(shaded, {x, 0}, {x, image_size.height - 1}, cv::Scalar(70, 70, 70), 1);
  }
  for (int i = 1; i < config.cells_y; ++i) {
    const int y = i * image_size.height / config.cells_y;
    cv::line(shaded, {0, y}, {image_size.width - 1, y}, cv::Scalar(70, 70, 70), 1);
  }
  for (const CoverageView& view : views) {
    const cv::Scalar colour = view.rejected ? cv::Scalar(40, 40, 230) : cv::Scalar(60, 220, 60);
    cv::polylines(shaded, std::vector<std::vector<cv::Point>>{outline(view.corners, geometry)}, true, colour,
                  1, cv::LINE_AA);
    for (const cv::Point2f& p : view.corners) cv::circle(shaded, p, 1, colour, cv::FILLED, cv::LINE_AA);
  }
  int used = 0;
  for (const CoverageView& view : views) used += view.rejected ? 0 : 1;
  char caption[160];
  std::snprintf(caption, sizeof caption,
                "%d boards used, %d rejected | area %.0f%% | cells %.0f%% | max overlap %d", used,
                static_cast<int>(views.size()) - used, 100.0 * coverage.area_fraction,
                100.0 * coverage.cell_fraction, coverage.max_overlap);
  const double scale = std::max(0.35, image_size.width / 1400.0);
  cv::putText(shaded, caption, {6, image_size.height - 8}, cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(shaded, caption, {6, image_size.height - 8}, cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  coverage.image = shaded;
  return coverage;
}

}  // namespace thermolio::calib
