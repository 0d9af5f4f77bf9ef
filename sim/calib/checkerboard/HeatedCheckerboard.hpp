#pragma once
// A heated checkerboard seen by the simulated thermal camera: the input of the intrinsic calibration
// (paper §3.2b). Warm squares (a heater behind a high-emissivity coating) alternate with cold ones, inside a
// frame of the cold material, in front of a uniform wall. Each pixel integrates the radiance its footprint
// receives. The rays through the pixel CORNERS come from the TRUE camera model (distortion included:
// PinholeCamera::unproject) and are intersected with the board plane; a pixel whose four corners fall in
// one square (or all on the wall) takes that material's radiance; a pixel an edge crosses is integrated
// over edge_supersampling^2 points, mapped onto the board bilinearly between its corners' board
// coordinates (the mapping is smooth on the scale of a pixel: the error of that interpolation is far below
// 1e-3 px; the corner rays themselves are exact on every second corner and interpolated in between). A finite
// number of samples leaves a staircase on a slanted edge; with 16 x 16 samples it moves a corner by less than
// 0.01 px (with 3 x 3 it was ~0.07 px, differently for each corner, which is what limits the calibration's
// extrapolation into the image corners). The radiance image is then blurred by the lens's point-spread
// function (a Gaussian; an F/1 LWIR lens's diffraction spot is about a pixel), and each pixel handed to
// sim::ThermalImager as the blackbody temperature of its radiance, which adds the detector's noise (NETD) and
// quantisation. A symmetric blur does not move a corner, so the truth is exact: the inner corners' pixels
// come from the same camera model.
//
// Board frame (as calib::ChessboardGeometry): origin at the first inner corner, x along a row, y along a
// column, z = 0 on the board's face, +z into the board (away from a camera that sees its face).
// Square (i, j) (column i, row j, 0-based) spans x in [(i - 1) s, i s], y in [(j - 1) s, j s]; it is warm
// when i + j is even, so the four corner squares are warm for odd square counts.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "common/camera/PinholeCamera.hpp"
#include "common/config/CheckRules.hpp"
#include "common/config/Key.hpp"
#include "sim/thermal/ThermalImager.hpp"

namespace thermolio::sim {

// At least 4 squares along a side (3 inner corners).
inline config::Check<int> checkerboard_squares_check() { return config::at_least(4); }

struct HeatedCheckerboardConfig {
  int squares_cols = config::key(&squares_cols, "squares_cols", 9, checkerboard_squares_check(),
                                 "Squares along the board's x axis (9: 8 inner corners)");
  int squares_rows = config::key(&squares_rows, "squares_rows", 7, checkerboard_squares_check(),
                                 "Squares along the board's y axis (7: 6 inner corners)");
  double square_m = config::key(&square_m, "square_m", 0.06, config::positive, "Edge of one square, metres");
  // Cold frame around the squares. Narrow: the inner corners can then come close to the image border, where
  // the distortion is largest (the wall, 5 K colder than the cold squares, gives the detectors their edge).
  double margin_m = config::key(&margin_m, "margin_m", 0.01, config::non_negative,
                                "Width of the cold frame around the squares, metres");
  double warm_temperature_c =
      config::key(&warm_temperature_c, "warm_temperature_c", 31.0, "Temperature of the heated squares, degC");
  double cold_temperature_c = config::key(&cold_temperature_c, "cold_temperature_c", 26.0,
                                          "Temperature of the unheated squares and the frame, degC");
  // Heater non-uniformity: the warm squares get warmer along the board's x axis by this much per metre
  // (about 0.5 K over a 0.54 m board), so the detector cannot rely on a perfectly uniform board.
  double warm_gradient_k_per_m =
      config::key(&warm_gradient_k_per_m, "warm_gradient_k_per_m", 1.0,
                  "Heater non-uniformity along the board's x axis, kelvin per metre");
  double board_emissivity = config::key(&board_emissivity, "board_emissivity", 0.95, {config::positive, 1.0},
                                        "Emissivity of the board's surface, (0, 1]");
  double reflected_temperature_c = config::key(&reflected_temperature_c, "reflected_temperature_c", 21.0,
                                               "Apparent temperature of the room the board mirrors, degC");
  double background_temperature_c =
      config::key(&background_temperature_c, "background_temperature_c", 21.0,
                  "Temperature of the wall behind the board (a blackbody), degC");
  int edge_supersampling = config::key(&edge_supersampling, "edge_supersampling", 16, {1, 64},
                                       "Samples per pixel side where an edge crosses the pixel");
  double optics_blur_sigma_px = config::key(&optics_blur_sigma_px, "optics_blur_sigma_px", 0.6, {0.0, 5.0},
                                            "Sigma of the lens's point-spread function, pixels (0: none)");
};

// Throws config::KeyRefused (an std::invalid_argument) naming the field.
void validate(const HeatedCheckerboardConfig& config, const std::string& where = "HeatedCheckerboardConfig");

struct CheckerboardFrame {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint16_t> dn;  // row-major
  // The inner corners through the true model, row by row; nullopt where a corner is not in the image.
  std::vector<std::optional<Eigen::Vector2d>> true_corners_px;
};

class HeatedCheckerboardRenderer {
 public:
  // `imager`'s size is replaced by the camera's. Throws std::invalid_argument for an invalid board, camera
  // or imager configuration.
  HeatedCheckerboardRenderer(const HeatedCheckerboardConfig& board,
                             const camera::CameraIntrinsics& true_camera, ThermalImagerConfig imager);

  const HeatedCheckerboardConfig& board() const { return board_; }
  const camera::PinholeCamera& camera() const { return camera_; }
  int inner_corners_cols() const { return board_.squares_cols - 1; }
  int inner_corners_rows() const { return board_.squares_rows - 1; }
  // Inner corners in the board frame, row by row.
  std::vector<Eigen::Vector3d> inner_corners_board() const;
  // The board's outer outline (frame included) in the board frame, `per_side` points per side.
  std::vector<Eigen::Vector3d> outline_board(int per_side) const;
  // Centre of the board's face in the board frame.
  Eigen::Vector3d centre_board() const;

  // One frame of the board at T_cam_board (board frame -> camera optical frame) at time_s (drives the
  // imager's FPN and drift). Successive calls continue the imager's noise stream.
  CheckerboardFrame render(const Eigen::Isometry3d& T_cam_board, double time_s);

 private:
  double observed_radiance(double x_m, double y_m) const;
  // -1 outside the board, 0 on the frame, 1 + square index on a square: equal codes, same material.
  int material_code(double x_m, double y_m) const;

  HeatedCheckerboardConfig board_;
  camera::PinholeCamera camera_;
  ThermalImager imager_;
  // (width + 1) x (height + 1) pixel corners, row-major: the normalised coordinates (x/z, y/z) of their rays.
  std::vector<double> corner_xy_;
  double background_radiance_ = 0;
  double cold_radiance_ = 0;
  double warm_radiance_ = 0;        // observed radiance of a warm square at x = 0
  double warm_radiance_per_m_ = 0;  // its change along x (the heater's gradient)
};

}  // namespace thermolio::sim
