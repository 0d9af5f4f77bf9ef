#pragma once
// One thermal frame onto LiDAR points (paper §3.1, §3.4; issue 5 §2): every point with a finite position is
// projected into the frame with the camera pose at the exposure; a z-buffer of the projected points decides
// which of them the camera actually sees (a point behind a nearer surface gets no temperature); the visible
// points that may be painted sample the raw frame bilinearly and convert the DN to an object temperature
// with the radiometric model (emissivity and reflected temperature from FusionConfig), with a quality
// weight (ObservationWeight).
//
// Frames: T_world_cam = T_world_body * T_cam_body^-1. The caller computes T_cam_body from the rig file:
// T_cam_body = T_cam_lidar * T_imu_lidar^-1 (body = IMU; p_cam = T_cam_lidar p_lidar, p_imu = T_imu_lidar
// p_lidar), see camera_from_body() below.
//
// Occlusion: the projected points are sparse (~1 per 14 pixels per Avia scan), so depth (camera z) is kept
// per cell of zbuffer_cell_px, the nearest per cell, then the minimum over (2n+1)^2 cells
// (zbuffer_dilate_cells = n). Points that project up to n cells outside the image enter the z-buffer too,
// so an occluder just beyond the border still hides what is behind it at the border. A point is visible
// when its depth <= cell minimum + occlusion_tolerance_m + occlusion_tolerance_relative * depth + slope,
// where slope allows for the point's own surface receding across the window when its normal is known:
// (n + 1) * zbuffer_cell_px * depth / f * tan(incidence), tan capped at tan(max_incidence_deg) (a wall
// seen at 60 deg at 10 m rises ~0.25 m over 16 px; without this it would hide itself). Without a normal
// the slope term is 0.
//
// Mixed pixels: a painted point whose (2 edge_guard_px + 1)^2 pixel neighbourhood spans more than
// edge_guard_step_k (converted to DN with the model's slope at the reflected temperature: within ~30 % over
// -20 .. 60 degC) is not painted from this frame (beside_edge). Upward-facing surfaces can be corrected with
// the sky's temperature instead of the surroundings' (FusionConfig::reflect_sky_on_upward_surfaces).
//
// Speed: one pass over all points (transform, projection, z-buffer), a min filter over a few thousand
// cells, one pass over the painted in-image points. Scratch buffers live in the instance, so fuse() does
// not allocate after the first frames but is NOT thread-safe per instance: use one FrameFusion per thread.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "common/camera/PinholeCamera.hpp"
#include "common/fusion/FastProjector.hpp"
#include "common/fusion/FusionConfig.hpp"
#include "common/fusion/ObservationWeight.hpp"
#include "common/fusion/ThermalImageView.hpp"
#include "common/radiometry/RadiometricModel.hpp"

namespace thermolio::fusion {

struct Observation {
  uint32_t point_index = 0;  // into the world_points given to fuse()
  float temperature_c = 0;   // object temperature (emissivity / reflection corrected)
  float weight = 0;          // (0, 1], see ObservationWeight
};

// candidates = behind_or_outside + occluded + beside_edge + rejected_weight + rejected_radiometry + observed.
struct FrameFusionStats {
  std::size_t candidates = 0;         // points with paint != 0
  std::size_t behind_or_outside = 0;  // of those: not finite, behind the camera, beyond the fold, off image
  std::size_t occluded = 0;           // behind a nearer surface of the z-buffer
  std::size_t beside_edge = 0;        // a step of more than edge_guard_step_k within edge_guard_px (mixed)
  std::size_t rejected_weight = 0;    // weight 0 (incidence, range, border, blur) or no 4-pixel neighbourhood
  std::size_t rejected_radiometry = 0;  // DN gives an object temperature outside the radiometric table
  std::size_t observed = 0;             // appended to the output
  std::size_t zbuffer_points = 0;       // points (painted or not) that entered the z-buffer
};

// The camera's pose in the body (IMU) frame from the rig file's extrinsics: p_cam = T_cam_lidar p_lidar and
// p_imu = T_imu_lidar p_lidar give p_cam = T_cam_lidar T_imu_lidar^-1 p_imu.
inline Eigen::Isometry3d camera_from_body(const Eigen::Isometry3d& T_cam_lidar,
                                          const Eigen::Isometry3d& T_imu_lidar) {
  return T_cam_lidar * T_imu_lidar.inverse();
}

class FrameFusion {
 public:
  // Copies the camera and the radiometric model. Throws std::invalid_argument when the config is invalid
  // (FusionConfig::validate) or T_cam_body is not finite / not a rotation.
  FrameFusion(const camera::PinholeCamera& camera, const radiometry::RadiometricModel& radiometry,
              const Eigen::Isometry3d& T_cam_body, FusionConfig config);

  // Appends one Observation per painted, visible, accepted point to `out` and returns the counts.
  // `paint` flags which points may receive a temperature (the time window: paint.size() == points); every
  // point with a finite position takes part in the z-buffer. `normals` is empty (incidence weight 1) or one
  // per point (zero vector = unknown: weight 1, no slope tolerance). angular_rate_rad_s is |omega| at the
  // exposure (motion blur weight). Throws std::invalid_argument when the frame's size differs from the
  // camera's, its pixels are missing, a span's length does not match, or T_world_body is not finite.
  // Not thread-safe per instance (scratch buffers).
  FrameFusionStats fuse(const ThermalImageView& frame, const Eigen::Isometry3d& T_world_body,
                        double angular_rate_rad_s, std::span<const Eigen::Vector3f> world_points,
                        std::span<const Eigen::Vector3f> normals, std::span<const uint8_t> paint,
                        std::vector<Observation>& out) const;

  const FusionConfig& config() const { return config_; }
  const camera::PinholeCamera& camera() const { return camera_; }
  const Eigen::Isometry3d& T_cam_body() const { return T_cam_body_; }

 private:
  struct Candidate {
    uint32_t index;
    float u_px, v_px, depth_m, range_m;
    uint32_t cell;
  };
  struct Scratch {
    std::vector<Candidate> candidates;
    std::vector<float> cell_min_m;  // nearest depth per cell
    std::vector<float> row_min_m;   // after the horizontal pass of the min filter
    std::vector<float> window_min_m;
  };

  camera::PinholeCamera camera_;
  radiometry::RadiometricModel radiometry_;
  Eigen::Isometry3d T_cam_body_;
  FusionConfig config_;
  FastProjector projector_;
  ObservationWeights weights_;
  // z-buffer grid: cells over the image plus zbuffer_dilate_cells on each side.
  int pad_cells_ = 0;
  int grid_width_ = 0, grid_height_ = 0;
  float inverse_cell_px_ = 0;
  double slope_px_per_depth_ = 0;  // (n + 1) * cell_px / f: the slope tolerance per metre of depth per tan
  double max_tan_incidence_ = 0;
  double edge_step_dn_ = 0;  // edge_guard_step_k in DN
  double dn_lowest_ = 0, dn_highest_ = 0;  // DN outside these give no object temperature (precheck)
  mutable Scratch scratch_;
};

}  // namespace thermolio::fusion
