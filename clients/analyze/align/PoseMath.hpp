#pragma once
// Small pose arithmetic the alignment's stages share: yaw of a gravity-aligned pose, angle wrapping, and how
// far two poses move a cloud's points apart (the alignment's measure of "the same pose").
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>

namespace thermolio::analyze::align {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;

// The angle in (-180, 180].
inline double wrapped_deg(double deg) {
  deg = std::fmod(deg, 360.0);
  if (deg > 180) deg -= 360;
  if (deg <= -180) deg += 360;
  return deg;
}

// Rotation about z of T's x axis, degrees.
inline double yaw_deg_of(const Eigen::Isometry3d& T) {
  return std::atan2(T.linear()(1, 0), T.linear()(0, 0)) * kDegPerRad;
}

// RMS of |x p - y p| over every stride-th point, the stride chosen for at most ~max_points points.
template <typename Point>
double rms_displacement_m(std::span<const Point> points, const Eigen::Isometry3d& x,
                          const Eigen::Isometry3d& y, std::size_t max_points = 2000) {
  if (points.empty()) return 0;
  const std::size_t stride = std::max<std::size_t>(1, points.size() / max_points);
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < points.size(); i += stride, ++n) {
    const Eigen::Vector3d p = points[i].template cast<double>();
    sum += (x * p - y * p).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(n));
}

}  // namespace thermolio::analyze::align
