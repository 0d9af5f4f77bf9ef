#pragma once
// Least-squares plane through a few map points, for the point-to-plane residual of the LIO update: the
// LIO's options of common/geometry's plane fit, in the float form the update uses.
#include <Eigen/Core>
#include <optional>
#include <span>

namespace thermolio::lio {

// normal.dot(x) + offset = 0, |normal| = 1.
struct Plane {
  Eigen::Vector3f normal{0, 0, 1};
  float offset = 0;
  float signed_distance(const Eigen::Vector3f& x) const { return normal.dot(x) + offset; }
};

// The total-least-squares plane of the points (through their centroid, normal = direction of least
// variance); nullopt when any point is farther than max_distance_m from it (the FAST-LIO validity test:
// the neighbours do not lie on one plane), fewer than 3 points, or the points are degenerate (collinear or
// coincident: no second direction of spread).
std::optional<Plane> fit_plane(std::span<const Eigen::Vector3f> points, float max_distance_m);

}  // namespace thermolio::lio
