#include "common/camera/PinholeCamera.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace thermolio::camera {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

std::string field_error(const char* field, const std::string& what, double value) {
  return std::string("CameraIntrinsics.") + field + ": " + what + ", got " + std::to_string(value);
}

void require_finite(double value, const char* field) {
  if (!std::isfinite(value)) throw std::invalid_argument(field_error(field, "must be finite", value));
}

double radial_factor(double k1, double k2, double k3, double r2) {
  return 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
}

// d r_d / d r for r_d = r * radial_factor(r^2), as a function of s = r^2.
double radial_slope(double k1, double k2, double k3, double s) {
  return 1.0 + s * (3.0 * k1 + s * (5.0 * k2 + s * 7.0 * k3));
}

}  // namespace

double radial_fold_radius_squared(double k1, double k2, double k3) {
  // Scan s = r^2 in small steps (the slope is a cubic in s, so a step of 1e-3 cannot step over a pair of
  // roots of practical size), then bisect the first sign change.
  constexpr double kMaxS = 400.0;  // r = 20
  constexpr double kStep = 1e-3;
  double previous = 0.0;
  for (double s = kStep; s <= kMaxS; s += kStep) {
    if (radial_slope(k1, k2, k3, s) <= 0.0) {
      double lo = previous, hi = s;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        (radial_slope(k1, k2, k3, mid) > 0.0 ? lo : hi) = mid;
      }
      return lo;
    }
    previous = s;
  }
  return kInfinity;
}

void validate(const CameraIntrinsics& in) {
  if (in.width_px <= 0) throw std::invalid_argument(field_error("width_px", "must be positive", in.width_px));
  if (in.height_px <= 0) {
    throw std::invalid_argument(field_error("height_px", "must be positive", in.height_px));
  }
  if (!std::isfinite(in.fx_px) || in.fx_px <= 0.0) {
    throw std::invalid_argument(field_error("fx_px", "must be positive and finite", in.fx_px));
  }
  if (!std::isfinite(in.fy_px) || in.fy_px <= 0.0) {
    throw std::invalid_argument(field_error("fy_px", "must be positive and finite", in.fy_px));
  }
  if (!std::isfinite(in.cx_px) || in.cx_px < -0.5 || in.cx_px > in.width_px - 0.5) {
    throw std::invalid_argument(
        field_error("cx_px", "must lie inside the image (-0.5 .. width - 0.5)", in.cx_px));
  }
  if (!std::isfinite(in.cy_px) || in.cy_px < -0.5 || in.cy_px > in.height_px - 0.5) {
    throw std::invalid_argument(
        field_error("cy_px", "must lie inside the image (-0.5 .. height - 0.5)", in.cy_px));
  }
  require_finite(in.k1, "k1");
  require_finite(in.k2, "k2");
  require_finite(in.p1, "p1");
  require_finite(in.p2, "p2");
  require_finite(in.k3, "k3");

  const double fold_s = radial_fold_radius_squared(in.k1, in.k2, in.k3);
  if (std::isfinite(fold_s)) {
    // Largest distorted radius the model can produce, against the farthest image corner.
    const double max_distorted_r = std::sqrt(fold_s) * radial_factor(in.k1, in.k2, in.k3, fold_s);
    double corner_r = 0.0;
    for (double u : {-0.5, in.width_px - 0.5}) {
      for (double v : {-0.5, in.height_px - 0.5}) {
        corner_r = std::max(corner_r, std::hypot((u - in.cx_px) / in.fx_px, (v - in.cy_px) / in.fy_px));
      }
    }
    if (corner_r >= max_distorted_r) {
      throw std::invalid_argument(
          "CameraIntrinsics.k1/k2/k3: radial distortion is not monotone over the image: it folds back at "
          "undistorted radius " +
          std::to_string(std::sqrt(fold_s)) + " (distorted " + std::to_string(max_distorted_r) +
          "), before the image corner at distorted radius " + std::to_string(corner_r));
    }
  }
}

CameraIntrinsics intrinsics_from_field_of_view(int width_px, int height_px, double horizontal_fov_deg,
                                               double vertical_fov_deg, const DistortionCoefficients& d) {
  if (width_px <= 0) throw std::invalid_argument("intrinsics_from_field_of_view: width_px must be positive");
  if (height_px <= 0)
    throw std::invalid_argument("intrinsics_from_field_of_view: height_px must be positive");
  const double fold_s = radial_fold_radius_squared(d.k1, d.k2, d.k3);
  auto focal = [&](double fov_deg, int size_px, const char* name) {
    if (!std::isfinite(fov_deg) || fov_deg <= 0.0 || fov_deg >= 180.0) {
      throw std::invalid_argument(std::string("intrinsics_from_field_of_view: ") + name +
                                  " must be in (0, 180) degrees, got " + std::to_string(fov_deg));
    }
    const double x = std::tan(0.5 * fov_deg * std::numbers::pi / 180.0);
    if (x * x >= fold_s) {
      throw std::invalid_argument(std::string("intrinsics_from_field_of_view: ") + name + " " +
                                  std::to_string(fov_deg) +
                                  " deg reaches beyond the radius where the distortion folds back");
    }
    const double distorted = x * radial_factor(d.k1, d.k2, d.k3, x * x);
    return 0.5 * size_px / distorted;
  };
  CameraIntrinsics in;
  in.width_px = width_px;
  in.height_px = height_px;
  in.fx_px = focal(horizontal_fov_deg, width_px, "horizontal_fov_deg");
  in.fy_px = focal(vertical_fov_deg, height_px, "vertical_fov_deg");
  in.cx_px = 0.5 * (width_px - 1);
  in.cy_px = 0.5 * (height_px - 1);
  in.k1 = d.k1;
  in.k2 = d.k2;
  in.p1 = d.p1;
  in.p2 = d.p2;
  in.k3 = d.k3;
  validate(in);
  return in;
}

PinholeCamera::PinholeCamera(const CameraIntrinsics& intrinsics) : intrinsics_(intrinsics) {
  validate(intrinsics_);
  fold_radius_squared_ = radial_fold_radius_squared(intrinsics_.k1, intrinsics_.k2, intrinsics_.k3);
}

Eigen::Vector2d PinholeCamera::distort_normalized(const Eigen::Vector2d& p) const {
  const auto& in = intrinsics_;
  const double x = p.x(), y = p.y();
  const double r2 = x * x + y * y;
  const double radial = radial_factor(in.k1, in.k2, in.k3, r2);
  return {x * radial + 2.0 * in.p1 * x * y + in.p2 * (r2 + 2.0 * x * x),
          y * radial + in.p1 * (r2 + 2.0 * y * y) + 2.0 * in.p2 * x * y};
}

std::optional<Eigen::Vector2d> PinholeCamera::undistort_normalized(const Eigen::Vector2d& target) const {
  if (!target.allFinite()) return std::nullopt;
  const auto& in = intrinsics_;
  const double tolerance = 1e-7 / std::max(in.fx_px, in.fy_px);  // 1e-7 px
  Eigen::Vector2d p = target;
  // Start inside the invertible disc.
  if (p.squaredNorm() >= fold_radius_squared_) p *= std::sqrt(0.5 * fold_radius_squared_ / p.squaredNorm());
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Eigen::Vector2d residual = distort_normalized(p) - target;
    if (residual.norm() < tolerance) return p;
    const double x = p.x(), y = p.y();
    const double r2 = x * x + y * y;
    const double radial = radial_factor(in.k1, in.k2, in.k3, r2);
    const double d_radial_d_r2 = in.k1 + r2 * (2.0 * in.k2 + r2 * 3.0 * in.k3);
    Eigen::Matrix2d jacobian;
    jacobian(0, 0) = radial + 2.0 * x * x * d_radial_d_r2 + 2.0 * in.p1 * y + 6.0 * in.p2 * x;
    jacobian(0, 1) = 2.0 * x * y * d_radial_d_r2 + 2.0 * in.p1 * x + 2.0 * in.p2 * y;
    jacobian(1, 0) = 2.0 * x * y * d_radial_d_r2 + 2.0 * in.p1 * x + 2.0 * in.p2 * y;
    jacobian(1, 1) = radial + 2.0 * y * y * d_radial_d_r2 + 6.0 * in.p1 * y + 2.0 * in.p2 * x;
    const double det = jacobian.determinant();
    if (!std::isfinite(det) || std::abs(det) < 1e-300) return std::nullopt;
    Eigen::Vector2d step = jacobian.inverse() * residual;
    // Damp steps that would leave the invertible disc.
    Eigen::Vector2d next = p - step;
    for (int halving = 0; halving < 30 && next.squaredNorm() >= fold_radius_squared_; ++halving) {
      step *= 0.5;
      next = p - step;
    }
    if (next.squaredNorm() >= fold_radius_squared_) return std::nullopt;
    p = next;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector2d> PinholeCamera::project_unbounded(const Eigen::Vector3d& point) const {
  if (!point.allFinite() || !(point.z() > 0.0)) return std::nullopt;
  const Eigen::Vector2d normalized(point.x() / point.z(), point.y() / point.z());
  if (!(normalized.squaredNorm() < fold_radius_squared_)) return std::nullopt;
  const Eigen::Vector2d distorted = distort_normalized(normalized);
  return Eigen::Vector2d(intrinsics_.fx_px * distorted.x() + intrinsics_.cx_px,
                         intrinsics_.fy_px * distorted.y() + intrinsics_.cy_px);
}

std::optional<Eigen::Vector2d> PinholeCamera::project(const Eigen::Vector3d& point) const {
  auto pixel = project_unbounded(point);
  if (pixel && !in_image(*pixel)) return std::nullopt;
  return pixel;
}

std::optional<Eigen::Vector3d> PinholeCamera::unproject(const Eigen::Vector2d& pixel) const {
  if (!pixel.allFinite()) return std::nullopt;
  const Eigen::Vector2d distorted((pixel.x() - intrinsics_.cx_px) / intrinsics_.fx_px,
                                  (pixel.y() - intrinsics_.cy_px) / intrinsics_.fy_px);
  const auto normalized = undistort_normalized(distorted);
  if (!normalized) return std::nullopt;
  return Eigen::Vector3d(normalized->x(), normalized->y(), 1.0).normalized();
}

bool PinholeCamera::in_image(const Eigen::Vector2d& pixel) const {
  return pixel.x() >= -0.5 && pixel.x() < intrinsics_.width_px - 0.5 && pixel.y() >= -0.5 &&
         pixel.y() < intrinsics_.height_px - 0.5;
}

}  // namespace thermolio::camera
