#pragma once
// One still position of the rig in a calibration of several (livox_camera_calib's multi-scene mode): the
// LiDAR edges of its accumulated scan and the thermal edges of its mean image. All views share the one
// T_cam_lidar being estimated; each view keeps its own data association (its points are matched only to its
// own image's edges). The pointers are borrowed: both must outlive the call they are passed to.
#include "common/calib/extrinsic/ThermalEdges.hpp"
#include "common/calib/lidar_edges/LidarEdge.hpp"

namespace thermolio::calib {

struct ExtrinsicView {
  const LidarEdges* lidar_edges = nullptr;
  const ThermalEdges* thermal_edges = nullptr;
};

}  // namespace thermolio::calib
