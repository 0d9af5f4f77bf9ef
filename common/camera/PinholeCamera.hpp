#pragma once
// A pinhole camera with OpenCV's distortion model (paper §3.2 eq. 1-2) over CameraIntrinsics: the geometry of
// the thermal imager for the simulator (ray casting), the fusion (projecting LiDAR points) and calibration.
// Pure Eigen: common/ does not pull in OpenCV; the tests check this code against cv::projectPoints and
// cv::undistortPoints.
//
// Conventions (as OpenCV): optical frame z forward, x right, y down; pixel (0, 0) is the centre of the
// top-left pixel, so the image covers u in [-0.5, width - 0.5) and v in [-0.5, height - 0.5).
//
// The polynomial radial model r_d = r (1 + k1 r^2 + k2 r^4 + k3 r^6) is only invertible up to the radius
// where it folds back (d r_d / d r = 0). Beyond that radius a point far outside the field of view would
// land inside the image, so project() refuses such points, and validation refuses intrinsics whose fold
// lies inside the image.
#include <Eigen/Core>
#include <optional>

#include "common/camera/CameraIntrinsics.hpp"

namespace thermolio::camera {

struct DistortionCoefficients {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;  // OpenCV meaning, see CameraIntrinsics
};

// Throws std::invalid_argument naming the field ("CameraIntrinsics.fx_px ...") when a size is not positive,
// a focal length is not positive and finite, the principal point is not finite or lies outside the image,
// a coefficient is not finite, or the radial distortion folds back inside the image.
void validate(const CameraIntrinsics& intrinsics);

// Intrinsics with the principal point at the image centre and focal lengths chosen so that the rays at
// +-horizontal_fov/2 (on the horizontal axis through the principal point) and +-vertical_fov/2 (on the
// vertical axis) land on the image edges after radial distortion. Tangential terms are left out of this
// definition (they shift the image by a fraction of a pixel and would make the two edges differ).
// Throws std::invalid_argument naming the argument when a size is not positive, a field of view is not in
// (0, 180) degrees, or the distorted edge cannot be reached (distortion folds first).
CameraIntrinsics intrinsics_from_field_of_view(int width_px, int height_px, double horizontal_fov_deg,
                                               double vertical_fov_deg,
                                               const DistortionCoefficients& distortion = {});

class PinholeCamera {
 public:
  // Validates (see validate()).
  explicit PinholeCamera(const CameraIntrinsics& intrinsics);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  int width_px() const { return intrinsics_.width_px; }
  int height_px() const { return intrinsics_.height_px; }

  // Distorted pixel of a point in the optical frame; nullopt when it is not in front of the camera
  // (z <= 0), lies beyond the radius where the distortion folds, or falls outside the image.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& point_camera) const;
  // As project(), without the cut at the image border (for points just outside, e.g. to clip edges).
  std::optional<Eigen::Vector2d> project_unbounded(const Eigen::Vector3d& point_camera) const;

  // Unit ray in the optical frame through a (distorted) pixel, by Newton iteration on the distortion
  // until the reprojection is within 1e-7 px; nullopt for a non-finite pixel or one that does not
  // converge (only possible far outside the image). Pixels outside the image are accepted.
  std::optional<Eigen::Vector3d> unproject(const Eigen::Vector2d& pixel) const;

  // The distortion on normalised coordinates (x/z, y/z) -> distorted normalised coordinates (eq. 2).
  Eigen::Vector2d distort_normalized(const Eigen::Vector2d& undistorted) const;
  // Its inverse; nullopt when Newton does not converge inside the invertible radius.
  std::optional<Eigen::Vector2d> undistort_normalized(const Eigen::Vector2d& distorted) const;

  bool in_image(const Eigen::Vector2d& pixel) const;

  // Squared undistorted radius (x^2 + y^2 of normalised coordinates) where radial distortion folds back;
  // +infinity when it never does.
  double fold_radius_squared() const { return fold_radius_squared_; }

 private:
  CameraIntrinsics intrinsics_;
  double fold_radius_squared_;
};

// Squared undistorted radius where r (1 + k1 r^2 + k2 r^4 + k3 r^6) stops increasing (first root of its
// derivative), searched up to r = 20 (87 degrees off axis); +infinity when it keeps increasing.
double radial_fold_radius_squared(double k1, double k2, double k3);

}  // namespace thermolio::camera
