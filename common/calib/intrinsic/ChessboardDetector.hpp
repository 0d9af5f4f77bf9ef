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
#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"

namespace thermolio::calib {

struct ChessboardDetectorConfig {
  ThermalPreprocessConfig preprocess = config::group(&preprocess, "preprocess");
  bool try_inverted =
      config::key(&try_inverted, "try_inverted", true, "Also look for the board in the inverted frame");
  bool use_sector_based = config::key(&use_sector_based, "use_sector_based", true,
                                      "Detect with OpenCV's sector-based findChessboardCornersSB");
  bool use_classic = config::key(&use_classic, "use_classic", true,
                                 "Detect with the classic findChessboardCorners after the sector-based one "
                                 "failed");
  // The classic detector on the inverted frame too. Off by default: where it fails (a board too small or too
  // oblique) it searches for seconds per frame, and the sector-based detector reads both polarities anyway.
  bool classic_try_inverted =
      config::key(&classic_try_inverted, "classic_try_inverted", false,
                  "The classic detector on the inverted frame too (slow where it fails: seconds per frame)");
  bool refine_subpixel =
      config::key(&refine_subpixel, "refine_subpixel", true, "Refine every detection with cornerSubPix");
  // upper bound; shrunk to stay within half a square
  int subpixel_half_window_px = config::key(
      &subpixel_half_window_px, "subpixel_half_window_px", 8, config::at_least(1),
      "Largest half-size of the cornerSubPix window, pixels (shrunk to stay within half a square)");
  int subpixel_max_iterations = config::key(&subpixel_max_iterations, "subpixel_max_iterations", 40,
                                            config::at_least(1), "cornerSubPix iterations at most");
  double subpixel_epsilon_px =
      config::key(&subpixel_epsilon_px, "subpixel_epsilon_px", 1e-3, config::positive,
                  "cornerSubPix stops when a corner moves less than this, pixels");
};

// The keys' own checks (preprocess.* too) and the rules across keys; throws config::KeyRefused (an
// std::invalid_argument) naming `where`.<key>, e.g. when no detector is enabled.
void validate(const ChessboardDetectorConfig& config, const std::string& where = "intrinsic.detector");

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
