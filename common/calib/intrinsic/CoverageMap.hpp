#pragma once
// Where in the image the calibration has seen the board (paper §3.2b): the distortion is only constrained
// where corners fell, so a calibration whose boards all sat near the centre extrapolates into the corners.
// The map shades every pixel by how many used boards covered it, draws each board's outline (green used,
// red rejected) and its corners, and states two figures: the share of the image area under at least one
// used board, and the share of grid cells holding at least one used corner.
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "common/calib/intrinsic/ChessboardGeometry.hpp"
#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct CoverageMapConfig {
  int cells_x = config::key(&cells_x, "cells_x", 10, config::at_least(1),
                            "Columns of the grid whose share of cells the boards cover (cell_fraction)");
  int cells_y = config::key(&cells_y, "cells_y", 8, config::at_least(1),
                            "Rows of the grid whose share of cells the boards cover (cell_fraction)");
};

// The keys' own checks; throws config::KeyRefused (an std::invalid_argument) naming `where`.<key>.
void validate(const CoverageMapConfig& config, const std::string& where = "intrinsic.coverage");

struct CoverageView {
  std::vector<cv::Point2f> corners;  // geometry.corner_count(), row by row
  bool rejected = false;
};

struct Coverage {
  double area_fraction = 0;  // share of image pixels inside at least one used board's outline
  double cell_fraction = 0;  // share of cells_x x cells_y cells holding at least one used corner
  int max_overlap = 0;       // most used boards over one pixel
  cv::Mat image;             // CV_8UC3, the image size
};

// Throws std::invalid_argument when the image size is not positive or a view's corner count does not match.
Coverage image_coverage(const std::vector<CoverageView>& views, const ChessboardGeometry& geometry,
                        cv::Size image_size, const CoverageMapConfig& config = {});

}  // namespace thermolio::calib
