#include "sim/thermal/PixelRays.hpp"

#include <stdexcept>
#include <string>

namespace thermolio::sim {

camera::CameraIntrinsics simulated_thermal_camera_intrinsics() {
  return camera::intrinsics_from_field_of_view(640, 512, 88.5, 73.2, {-0.30, 0.12, 1e-3, -5e-4, -0.02});
}

PixelRays::PixelRays(const camera::PinholeCamera& camera)
    : width_px_(camera.width_px()), height_px_(camera.height_px()) {
  rays_.reserve(static_cast<std::size_t>(width_px_) * height_px_);
  for (int v = 0; v < height_px_; ++v) {
    for (int u = 0; u < width_px_; ++u) {
      const auto ray = camera.unproject({static_cast<double>(u), static_cast<double>(v)});
      if (!ray) {
        throw std::runtime_error("PixelRays: pixel (" + std::to_string(u) + ", " + std::to_string(v) +
                                 ") has no ray under this camera's distortion");
      }
      rays_.push_back(ray->cast<float>());
    }
  }
}

}  // namespace thermolio::sim
