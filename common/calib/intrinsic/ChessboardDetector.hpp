#pragma once
// Chessboard corners in one thermal frame or photograph (paper §3.2b): preprocessing (ThermalPreprocessing),
// OpenCV's detectors and sub-pixel refinement. The sector-based detector (findChessboardCornersSB, robust to
// blur and low contrast, as a heated board gives) runs first, the classic quad detector
// (findChessboardCorners) second; the sector-based one on the image as it is and inverted. The corners are
// then refined with cornerSubPix on the normalised frame in float (no 8-bit steps, no CLAHE: it bends
// intensities locally), in a window that stays inside one square.
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "common/calib/intrinsic/ChessboardGeometry.hpp"
#include "common/calib/intrinsic/ThermalPreprocessing.hpp"

namespace thermolio::calib {

struct ChessboardDetectorConfig {
  ThermalPreprocessConfig preprocess;
  bool try_inverted = true;      // also look for the board in the inverted frame
  bool use_sector_based = true;  // findChessboardCornersSB
  bool use_classic = true;       // findChessboardCorners (+ cornerSubPix), after the sector-based one failed
  // The classic detector on the inverted frame too. Off by default: where it fails (a board too small or too
  // oblique) it searches for seconds per frame, and the sector-based detector reads both polarities anyway.
  bool classic_try_inverted = false;
  bool refine_subpixel = true;      // cornerSubPix on every detection
  int subpixel_half_window_px = 8;  // upper bound; shrunk to stay within half a square
  int subpixel_max_iterations = 40;
  double subpixel_epsilon_px = 1e-3;
};

// Throws std::invalid_argument naming the field (preprocess.*, subpixel_*), or when no detector is enabled.
void validate(const ChessboardDetectorConfig& config);

struct ChessboardDetection {
  bool found = false;
  std::vector<cv::Point2f> corners;  // geometry.corner_count() corners, row by row; empty when not found
  bool inverted = false;             // found in the inverted frame
  std::string method;                // "sector-based" or "classic"; empty when not found
};

// Throws std::invalid_argument for a bad image (see normalize_to_8bit) or configuration.
ChessboardDetection detect_chessboard(const cv::Mat& image, const ChessboardGeometry& geometry,
                                      const ChessboardDetectorConfig& config = {});

}  // namespace thermolio::calib
