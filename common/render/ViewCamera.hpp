#pragma once
// The virtual camera of a rendering: where it looks from, how world points land on pixels, and how large a
// metre is at a given depth. Optical convention like common/camera: x right, y down, z forward.
#include <Eigen/Core>
#include <span>

#include "common/fusion/VoxelRecord.hpp"
#include "common/render/RenderConfig.hpp"

namespace thermolio::render {

// A rectangle of pixels: the 3D view in the image, or the part of the view a camera is fitted to.
struct Viewport {
  int x_px = 0, y_px = 0, width_px = 0, height_px = 0;
};

struct ViewCamera {
  RenderConfig::Projection projection = RenderConfig::Projection::kPerspective;
  Eigen::Matrix3f R_cam_world = Eigen::Matrix3f::Identity();  // rows: right, down, forward
  Eigen::Vector3f eye_m = Eigen::Vector3f::Zero();
  Eigen::Vector3d target_m = Eigen::Vector3d::Zero();
  float focal_px = 1;          // perspective: pixels per unit of x/z
  float pixels_per_m = 1;      // orthographic
  float cx_px = 0, cy_px = 0;  // where the optical axis meets the view (view pixel coordinates)
  float near_m = 0.01f;        // nearer points (or behind the eye) are not drawn

  // Viewport pixel coordinates (pixel i covers [i, i+1)) and the depth along the view axis, metres.
  // False when the point is nearer than near_m; the pixel may lie outside the viewport.
  bool project(const Eigen::Vector3f& p_world_m, float& u_px, float& v_px, float& depth_m) const {
    const Eigen::Vector3f c = R_cam_world * (p_world_m - eye_m);
    if (!(c.z() > near_m)) return false;
    if (projection == RenderConfig::Projection::kPerspective) {
      const float inv = focal_px / c.z();
      u_px = cx_px + c.x() * inv;
      v_px = cy_px + c.y() * inv;
    } else {
      u_px = cx_px + c.x() * pixels_per_m;
      v_px = cy_px + c.y() * pixels_per_m;
    }
    depth_m = c.z();
    return true;
  }

  // Pixels per metre across the view at this depth (orthographic: everywhere the same).
  float pixels_per_m_at(float depth_m) const {
    return projection == RenderConfig::Projection::kPerspective ? focal_px / depth_m : pixels_per_m;
  }

  double target_distance_m() const { return (target_m - eye_m.cast<double>()).norm(); }
};

// The camera of `config` for these voxels, fitted to `viewport` (in the pixel coordinates the camera
// projects into; its centre becomes the principal point, its height spans vertical_fov_deg): given
// eye/target where set, else placed so that the cloud's robust extent (0.5 .. 99.5 % along each view
// axis, so a few stray voxels do not shrink the model to a dot) fills the viewport with a small margin.
// Throws std::invalid_argument when there is no finite voxel position.
ViewCamera fit_view(std::span<const fusion::VoxelRecord> voxels, const RenderConfig& config,
                    const Viewport& viewport);

}  // namespace thermolio::render
