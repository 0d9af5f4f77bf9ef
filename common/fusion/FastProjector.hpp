#pragma once
// camera::PinholeCamera::project_unbounded() without std::optional and with the intrinsics in plain
// members, inlined into the fusion's per-point loop. Same arithmetic in the same order, so the pixels are
// identical to PinholeCamera's (the unit test checks 1e-6 px, with distortion).
#include <cmath>

#include "common/camera/PinholeCamera.hpp"

namespace thermolio::fusion {

class FastProjector {
 public:
  explicit FastProjector(const camera::PinholeCamera& camera)
      : fx_(camera.intrinsics().fx_px),
        fy_(camera.intrinsics().fy_px),
        cx_(camera.intrinsics().cx_px),
        cy_(camera.intrinsics().cy_px),
        k1_(camera.intrinsics().k1),
        k2_(camera.intrinsics().k2),
        k3_(camera.intrinsics().k3),
        p1_(camera.intrinsics().p1),
        p2_(camera.intrinsics().p2),
        fold_r2_(camera.fold_radius_squared()),
        width_(camera.width_px()),
        height_(camera.height_px()) {}

  // Distorted pixel of a camera-frame point; false when not in front (z <= 0), not finite, or beyond the
  // distortion's fold radius (as PinholeCamera::project_unbounded).
  bool project_unbounded(double x, double y, double z, double& u, double& v) const {
    if (!(z > 0.0) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return false;
    const double nx = x / z, ny = y / z;
    const double r2 = nx * nx + ny * ny;
    if (!(r2 < fold_r2_)) return false;
    const double radial = 1.0 + r2 * (k1_ + r2 * (k2_ + r2 * k3_));
    const double dx = nx * radial + 2.0 * p1_ * nx * ny + p2_ * (r2 + 2.0 * nx * nx);
    const double dy = ny * radial + p1_ * (r2 + 2.0 * ny * ny) + 2.0 * p2_ * nx * ny;
    u = fx_ * dx + cx_;
    v = fy_ * dy + cy_;
    return true;
  }
  // As PinholeCamera::in_image.
  bool in_image(double u, double v) const {
    return u >= -0.5 && u < width_ - 0.5 && v >= -0.5 && v < height_ - 0.5;
  }
  bool project(double x, double y, double z, double& u, double& v) const {
    return project_unbounded(x, y, z, u, v) && in_image(u, v);
  }

  int width_px() const { return width_; }
  int height_px() const { return height_; }
  double fx_px() const { return fx_; }
  double fy_px() const { return fy_; }

 private:
  double fx_, fy_, cx_, cy_, k1_, k2_, k3_, p1_, p2_, fold_r2_;
  int width_, height_;
};

}  // namespace thermolio::fusion
