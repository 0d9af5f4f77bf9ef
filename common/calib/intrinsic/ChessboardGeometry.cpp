#include "common/calib/intrinsic/ChessboardGeometry.hpp"

#include <cmath>
#include <stdexcept>

namespace thermolio::calib {

std::vector<cv::Point3f> ChessboardGeometry::object_points() const {
  std::vector<cv::Point3f> points;
  points.reserve(static_cast<std::size_t>(corner_count()));
  for (int r = 0; r < inner_corners_rows; ++r) {
    for (int c = 0; c < inner_corners_cols; ++c) {
      points.emplace_back(static_cast<float>(c * square_m), static_cast<float>(r * square_m), 0.0f);
    }
  }
  return points;
}

std::string ChessboardGeometry::pattern_text() const {
  return std::to_string(inner_corners_cols) + "x" + std::to_string(inner_corners_rows);
}

void validate(const ChessboardGeometry& g) {
  // Below 3 x 3 inner corners the board's homography is barely constrained and OpenCV's detectors refuse it.
  if (g.inner_corners_cols < 3) {
    throw std::invalid_argument("ChessboardGeometry.inner_corners_cols must be >= 3, got " +
                                std::to_string(g.inner_corners_cols));
  }
  if (g.inner_corners_rows < 3) {
    throw std::invalid_argument("ChessboardGeometry.inner_corners_rows must be >= 3, got " +
                                std::to_string(g.inner_corners_rows));
  }
  if (!std::isfinite(g.square_m) || g.square_m <= 0.0) {
    throw std::invalid_argument("ChessboardGeometry.square_m must be positive and finite, got " +
                                std::to_string(g.square_m));
  }
}

ChessboardGeometry parse_chessboard_pattern(const std::string& text, double square_m,
                                            const std::string& what) {
  const auto x = text.find_first_of("xX");
  auto bad = [&]() {
    return std::invalid_argument(what + " '" + text + "': expected COLSxROWS of inner corners, e.g. 8x6");
  };
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) throw bad();
  auto parse_int = [&](const std::string& part) {
    if (part.empty() || part.size() > 4) throw bad();
    for (char ch : part) {
      if (ch < '0' || ch > '9') throw bad();
    }
    return std::stoi(part);
  };
  ChessboardGeometry g;
  g.inner_corners_cols = parse_int(text.substr(0, x));
  g.inner_corners_rows = parse_int(text.substr(x + 1));
  g.square_m = square_m;
  try {
    validate(g);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(what + " '" + text + "': " + e.what());
  }
  return g;
}

}  // namespace thermolio::calib
