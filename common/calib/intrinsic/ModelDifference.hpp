#pragma once
// How far apart two camera models put the same pixel, over the whole image: for a grid of pixels u,
//   d(u) = | project_reference( unproject_estimate(u) ) - u |,
// i.e. the ray the estimated model assigns to u, seen by the reference (true) model. A model whose focal
// length and distortion trade off against each other inside the board's coverage but drift apart in the
// image corners shows it here, where the reprojection RMS on the board's corners cannot.
#include <Eigen/Core>
#include <cstddef>

#include "common/camera/CameraIntrinsics.hpp"

namespace thermolio::calib {

struct ModelDifference {
  double max_px = 0;
  double rms_px = 0;
  double mean_px = 0;
  Eigen::Vector2d worst_pixel{0, 0};  // where max_px occurs
  std::size_t samples = 0;
  // Grid pixels the estimate could not unproject or the reference could not project (counted, not in the
  // statistics); non-zero means the models disagree about which rays the image holds at all.
  std::size_t failed = 0;
};

// Over pixel centres every grid_step_px from (0, 0) to (width - 1, height - 1), the last row and column
// included. Throws std::invalid_argument when the image sizes differ, grid_step_px is not positive, or either
// model is invalid (camera::validate, naming which).
ModelDifference model_difference(const camera::CameraIntrinsics& reference,
                                 const camera::CameraIntrinsics& estimate, double grid_step_px = 4.0);

}  // namespace thermolio::calib
