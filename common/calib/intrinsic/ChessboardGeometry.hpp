#pragma once
// The checkerboard target of the intrinsic calibration (paper §3.2b): its inner-corner grid and square size.
// Board frame: origin at the first inner corner, x along a row of corners (columns), y along a column
// (rows), z = 0 on the board, so inner corner (c, r) sits at (c * square_m, r * square_m, 0) (the M_j of
// eq. 3-4). Corners are ordered row by row as OpenCV's chessboard detectors return them.
#include <opencv2/core/types.hpp>
#include <string>
#include <vector>

namespace thermolio::calib {

struct ChessboardGeometry {
  int inner_corners_cols = 8;  // corners per row (a 9 x 7-square board has 8 x 6 inner corners)
  int inner_corners_rows = 6;
  double square_m = 0.06;

  int corner_count() const { return inner_corners_cols * inner_corners_rows; }
  cv::Size pattern_size() const { return {inner_corners_cols, inner_corners_rows}; }
  // The inner corners in the board frame, row by row (cv::Point3f as cv::calibrateCamera takes them).
  std::vector<cv::Point3f> object_points() const;
  // "COLSxROWS" of inner corners, e.g. "8x6".
  std::string pattern_text() const;
};

// Throws std::invalid_argument naming the field when a corner count is below 3 or the square size is not
// positive and finite.
void validate(const ChessboardGeometry& geometry);

// Parses "COLSxROWS" (inner corners, e.g. "9x6"); throws std::invalid_argument naming `what` (the option
// the text came from) when it is malformed.
ChessboardGeometry parse_chessboard_pattern(const std::string& text, double square_m,
                                            const std::string& what);

}  // namespace thermolio::calib
