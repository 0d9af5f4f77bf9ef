#pragma once
// How well two clouds agree under a pose: for each point of B (moved into A's frame) its nearest point of A
// and the distance to A's surface there (along A's normal). From that: the overlap (the fraction of B that
// lies on A's surface), the inlier RMSE, and how firmly those inliers fix the pose (the constraint: a long
// flat wall fits everywhere along itself; an alignment on it alone is not trustworthy however small its
// RMSE).
//
// A SurfaceIndex is built once per cloud A and answers for any pose and any B; not thread-safe. PCL stays
// in the .cpp.
#include <Eigen/Geometry>
#include <cstddef>
#include <memory>
#include <string>

#include "clients/analyze/align/AlignCloud.hpp"

namespace thermolio::analyze::align {

// A point of B agrees with A when A has a point within neighbour_distance_m (about twice A's spacing) and
// B's point lies within surface_distance_m of A's surface there (point-to-plane).
// The values come from the alignment's Config (one tolerance per level, as keys).
struct AgreementTolerance {
  double neighbour_distance_m = 0;
  double surface_distance_m = 0;
};

struct SurfaceAgreement {
  std::size_t points = 0;       // of B
  std::size_t inliers = 0;      // on A's surface within the tolerance
  double overlap_fraction = 0;  // inliers / points
  double fitness_m2 = 0;        // mean squared point-to-plane distance of the inliers
  double rmse_m = 0;            // its square root
  // The inliers' point-to-plane constraint on x, y, z and yaw (yaw as the displacement at the inliers' RMS
  // horizontal radius, so all four are metres), normalised per inlier: its smallest eigenvalue, between 0
  // (a direction the inliers do not fix at all, e.g. along a lone wall) and about 1/3 (surfaces facing
  // every way), and that direction's dominant axis ("x", "y", "z", "yaw").
  double weakest_constraint = 0;
  std::string weakest_direction;
};

class SurfaceIndex {
 public:
  // `a` needs its normals (estimate_normals); points without one are matched by point distance alone.
  explicit SurfaceIndex(const AlignCloud& a);
  ~SurfaceIndex();
  SurfaceIndex(const SurfaceIndex&) = delete;
  SurfaceIndex& operator=(const SurfaceIndex&) = delete;

  SurfaceAgreement agreement(const AlignCloud& b, const Eigen::Isometry3d& a_from_b,
                             const AgreementTolerance& tolerance) const;

 private:
  struct Tree;
  const AlignCloud& a_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace thermolio::analyze::align
