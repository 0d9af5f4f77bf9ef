#pragma once
// `thermolio-sim checkerboard-views`: a heated checkerboard (sim/calib/checkerboard) at random poses seen
// through the simulator's TRUE camera, every view a 16-bit PNG of the DN: the `thermolio-calib intrinsic
// --images DIR` input. The truth beside it: the rig (true intrinsics) and each view's true inner corners.
//   OUT/frames/sim-NNN.png
//   OUT/truth/rig.yaml
//   OUT/truth/true-corners.csv   frame,corner,x_px,y_px (row by row; x_px and y_px empty where the corner is
//                                not in the image), 17 significant digits (exact)
#include <cstdint>
#include <string>

#include "sim/calib/checkerboard/CheckerboardPoses.hpp"
#include "sim/calib/checkerboard/HeatedCheckerboard.hpp"

namespace thermolio::sim {

struct CheckerboardViewsOptions {
  std::string out_dir;
  int views = 45;
  std::uint64_t seed = 1;  // poses and noise
  double netd_mk = 35.0;
  HeatedCheckerboardConfig board;
  CheckerboardPoseConfig poses;
};

struct CheckerboardViewsReport {
  std::size_t frames = 0;
  std::string frames_dir;
  std::string truth_rig;
  std::string true_corners_csv;
};

// Throws std::invalid_argument naming the option for a bad value, std::runtime_error naming the file when one
// cannot be written.
CheckerboardViewsReport run_checkerboard_views(const CheckerboardViewsOptions& options);

}  // namespace thermolio::sim
