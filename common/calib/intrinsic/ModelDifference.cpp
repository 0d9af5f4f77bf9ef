#include "common/calib/intrinsic/ModelDifference.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/camera/PinholeCamera.hpp"

namespace thermolio::calib {
namespace {

camera::PinholeCamera checked_camera(const camera::CameraIntrinsics& intrinsics, const char* which) {
  try {
    return camera::PinholeCamera(intrinsics);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("model_difference: the ") + which +
                                " model is invalid: " + e.what());
  }
}

// 0, step, 2 step, ... and always the last pixel centre.
std::vector<double> grid(int size_px, double step_px) {
  std::vector<double> values;
  for (double x = 0.0; x < size_px - 1; x += step_px) values.push_back(x);
  values.push_back(size_px - 1);
  return values;
}

}  // namespace

ModelDifference model_difference(const camera::CameraIntrinsics& reference,
                                 const camera::CameraIntrinsics& estimate, double grid_step_px) {
  if (!std::isfinite(grid_step_px) || grid_step_px <= 0.0) {
    throw std::invalid_argument("model_difference: grid_step_px must be positive, got " +
                                std::to_string(grid_step_px));
  }
  if (reference.width_px != estimate.width_px || reference.height_px != estimate.height_px) {
    throw std::invalid_argument(
        "model_difference: image sizes differ (reference " + std::to_string(reference.width_px) + " x " +
        std::to_string(reference.height_px) + ", estimate " + std::to_string(estimate.width_px) + " x " +
        std::to_string(estimate.height_px) + ")");
  }
  const camera::PinholeCamera truth = checked_camera(reference, "reference");
  const camera::PinholeCamera model = checked_camera(estimate, "estimate");
  ModelDifference result;
  double sum = 0, sum_squares = 0;
  for (double v : grid(reference.height_px, grid_step_px)) {
    for (double u : grid(reference.width_px, grid_step_px)) {
      const Eigen::Vector2d pixel(u, v);
      const auto ray = model.unproject(pixel);
      const auto back = ray ? truth.project_unbounded(*ray) : std::nullopt;
      if (!back) {
        ++result.failed;
        continue;
      }
      const double d = (*back - pixel).norm();
      sum += d;
      sum_squares += d * d;
      ++result.samples;
      if (d > result.max_px) {
        result.max_px = d;
        result.worst_pixel = pixel;
      }
    }
  }
  if (result.samples > 0) {
    result.mean_px = sum / static_cast<double>(result.samples);
    result.rms_px = std::sqrt(sum_squares / static_cast<double>(result.samples));
  }
  return result;
}

}  // namespace thermolio::calib
