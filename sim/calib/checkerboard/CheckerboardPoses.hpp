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
#include <string>
#include <vector>

#include "common/config/CheckRules.hpp"
#include "sim/calib/checkerboard/HeatedCheckerboard.hpp"

namespace thermolio::sim {

struct CheckerboardPoseConfig {
  double min_distance_m = config::key(&min_distance_m, "min_distance_m", 0.35, config::positive,
                                      "Nearest board centre from the camera, metres");
  // Far boards reach the image corners (their squares project small there); near ones fill the centre.
  double max_distance_m =
      config::key(&max_distance_m, "max_distance_m", 1.6, config::positive,
                  "Farthest board centre from the camera, metres; at least min_distance_m");
  double min_tilt_deg = config::key(&min_tilt_deg, "min_tilt_deg", 10.0, config::non_negative,
                                    "Smallest angle between the board's normal and the line of sight to its "
                                    "centre, degrees");
  double max_tilt_deg =
      config::key(&max_tilt_deg, "max_tilt_deg", 60.0, config::interval(0, true, 80, false),
                  "Largest angle between the board's normal and the line of sight, degrees; at least "
                  "min_tilt_deg");
  double max_roll_deg = config::key(&max_roll_deg, "max_roll_deg", 45.0, config::non_negative,
                                    "Largest roll of the board about its normal, degrees");
  // The board's outline stays this far inside the image.
  double edge_margin_px =
      config::key(&edge_margin_px, "edge_margin_px", 2.0, config::non_negative,
                  "The whole board, frame included, stays this far inside the image, pixels");
  // Neighbouring inner corners at least this far apart in the image: a board seen so far or so obliquely
  // that its squares shrink below this is what an operator would not record (detectors lose it).
  double min_corner_spacing_px =
      config::key(&min_corner_spacing_px, "min_corner_spacing_px", 9.0, config::non_negative,
                  "Neighbouring inner corners at least this far apart in the image, "
                  "pixels");
  int candidates_per_view = config::key(&candidates_per_view, "candidates_per_view", 300, config::positive,
                                        "Valid random poses drawn per view; the best one is kept");
  int max_draws_per_view =
      config::key(&max_draws_per_view, "max_draws_per_view", 20000, config::positive,
                  "Random draws per view before giving up; at least candidates_per_view");
};

// Throws config::KeyRefused (an std::invalid_argument) naming the field.
void validate(const CheckerboardPoseConfig& config, const std::string& where = "CheckerboardPoseConfig");

// T_cam_board of `views` poses. Throws std::runtime_error when no valid pose is found for a view within
// max_draws_per_view draws (board too large for the image at these distances).
std::vector<Eigen::Isometry3d> random_checkerboard_poses(const HeatedCheckerboardRenderer& renderer,
                                                         int views, std::uint64_t seed,
                                                         const CheckerboardPoseConfig& config = {});

}  // namespace thermolio::sim
