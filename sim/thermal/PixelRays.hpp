#pragma once
// The unit ray through every pixel centre of a camera, in its optical frame (z forward, x right, y down),
// row-major (index v * width + u): computed once per camera, then transformed by the camera pose and cast
// into the scene for each frame. Float, as the ray caster (Embree) takes them.
#include <Eigen/Core>
#include <vector>

#include "common/camera/PinholeCamera.hpp"

namespace thermolio::sim {

// The simulated camera of the paper (Table 1: 640 x 512, 88.5 x 73.2 deg) with the barrel distortion of a
// wide LWIR lens: k1 -0.30, k2 0.12, p1 1e-3, p2 -5e-4, k3 -0.02 (monotone well past the image corners;
// the camera tests check that). Focal lengths from the field of view through this distortion.
camera::CameraIntrinsics simulated_thermal_camera_intrinsics();

class PixelRays {
 public:
  // Throws std::runtime_error naming the pixel if a pixel cannot be unprojected (cannot happen for
  // validated intrinsics; guards against a future distortion model).
  explicit PixelRays(const camera::PinholeCamera& camera);

  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  const std::vector<Eigen::Vector3f>& rays() const { return rays_; }
  const Eigen::Vector3f& at(int u, int v) const { return rays_[static_cast<std::size_t>(v) * width_px_ + u]; }

 private:
  int width_px_;
  int height_px_;
  std::vector<Eigen::Vector3f> rays_;
};

}  // namespace thermolio::sim
