#pragma once
// A thermal anomaly found on the model's surfaces: a connected region of voxels warmer or colder than the
// background of their own surface, measured (where, how large, how much) and classified by shape and sign.
// Positions in the map's world frame.
#include <Eigen/Core>
#include <cstdint>
#include <string_view>
#include <vector>

namespace thermolio::anomaly {

// Mirrors idl AnomalyKind.
enum class AnomalyKind { kUnknown, kMoisture, kCrack, kDelamination, kThermalBridge };
std::string_view to_string(AnomalyKind kind);

struct Anomaly {
  AnomalyKind kind = AnomalyKind::kUnknown;
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();  // mean position of its voxels
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();    // axis-aligned size
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero();       // axis-aligned box
  Eigen::Vector3d max_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();      // of its surface, towards the observer side unknown
  double area_m2 = 0;               // on its surface (voxels projected onto its plane)
  double length_m = 0, width_m = 0; // along and across its longest direction on the surface
  double delta_temperature_c = 0;   // mean of (voxel - background) over the cluster
  double peak_delta_temperature_c = 0;
  double background_c = 0;          // its surface's background temperature
  double noise_c = 0;               // the local scatter the detection threshold was set against
  double edge_width_m = 0;          // 25 % -> 75 % of the peak: soft for defects, sharp for reflections
  double confidence = 0;            // 0..1
  std::uint32_t voxels = 0;
  std::vector<std::uint32_t> voxel_indices;  // into the detector's input
};

// A region set aside (reflections: large, uniform, sharp-edged): reported so a user sees why.
struct SetAside {
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  double area_m2 = 0, delta_temperature_c = 0, edge_width_m = 0;
  const char* reason = "";
};

}  // namespace thermolio::anomaly
