#pragma once
// Random poses of the heated checkerboard that together cover the image (paper §3.2b: "a checkerboard at
// different view angles"). The distortion is only observed where corners fall, so views are spread on
// purpose: view k aims at one of nine anchors in turn (centre, the four image corners, the four edge
// midpoints); among many random candidates (distance, tilt direction and angle, roll) whose whole board,
// frame included, stays inside the image and whose squares are large enough to detect, it keeps the one
// whose inner corners come closest to the anchor.
// Tilts between min_tilt_deg and max_tilt_deg make the views' planes differ, which Zhang's method needs.
// Seeded and deterministic on every platform (xoshiro256++ bits, no standard-library distributions).
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "sim/calib/checkerboard/HeatedCheckerboard.hpp"

namespace thermolio::sim {

struct CheckerboardPoseConfig {
  double min_distance_m = 0.35;  // board centre from the camera
  // Far boards reach the image corners (their squares project small there); near ones fill the centre.
  double max_distance_m = 1.6;
  double min_tilt_deg = 10.0;  // between the board's normal and the line of sight to its centre
  double max_tilt_deg = 60.0;
  double max_roll_deg = 45.0;  // about the board's normal
  double edge_margin_px = 2.0;
  // Neighbouring inner corners at least this far apart in the image: a board seen so far or so obliquely
  // that its squares shrink below this is what an operator would not record (detectors lose it).
  double min_corner_spacing_px = 9.0;  // the board's outline stays this far inside the image
  int candidates_per_view = 300;       // valid candidates drawn per view (the best one is kept)
  int max_draws_per_view = 20000;
};

// Throws std::invalid_argument naming the field.
void validate(const CheckerboardPoseConfig& config);

// T_cam_board of `views` poses. Throws std::runtime_error when no valid pose is found for a view within
// max_draws_per_view draws (board too large for the image at these distances).
std::vector<Eigen::Isometry3d> random_checkerboard_poses(const HeatedCheckerboardRenderer& renderer,
                                                         int views, std::uint64_t seed,
                                                         const CheckerboardPoseConfig& config = {});

}  // namespace thermolio::sim
