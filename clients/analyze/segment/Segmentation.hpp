#pragma once
// What SurfaceSegmenter returns: the structural components of a thermal voxel map (class, size, where,
// temperatures) and the component of every voxel. Positions are in the map's frame (a session's LIO world:
// gravity-aligned, z up), metres; temperatures in degC.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "clients/analyze/segment/SurfaceClass.hpp"

namespace thermolio::analyze::segment {

struct TemperatureSummary {
  double mean_c = 0, min_c = 0, max_c = 0, p5_c = 0, p95_c = 0;
  // Centroids of the hottest and the coldest working cell of the component (cell means, so a single noisy
  // voxel does not decide where the hot spot is).
  Eigen::Vector3d hottest_m = Eigen::Vector3d::Zero(), coldest_m = Eigen::Vector3d::Zero();
};

struct SegmentedComponent {
  uint32_t id = 0;  // its index in Segmentation::components
  SurfaceClass surface_class = SurfaceClass::kOther;
  std::size_t voxels = 0;
  // Surface area: each voxel counts its edge squared over the largest axis component of its surface's
  // normal (a voxelised plane holds one voxel per voxel-square of its projection on the dominant axis).
  double area_m2 = 0;
  Eigen::Vector3d min_m = Eigen::Vector3d::Zero(), max_m = Eigen::Vector3d::Zero();  // axis-aligned box
  TemperatureSummary temperature;
};

struct Segmentation {
  static constexpr uint32_t kNoComponent = 0xFFFFFFFFu;
  std::vector<SegmentedComponent> components;
  std::vector<uint32_t> voxel_component;  // per input voxel; kNoComponent for a non-finite one
  // The ground plane found (n . x + offset = 0, n up) and whether one was: without it heights count from
  // the lowest cell.
  bool ground_found = false;
  Eigen::Vector3d ground_normal = Eigen::Vector3d::UnitZ();
  double ground_offset_m = 0;
  std::size_t cells = 0, regions = 0;
  std::vector<std::string> notes;  // what the input lacked (no ground, no wall), for the report

  SurfaceClass class_of_voxel(std::size_t voxel) const {
    const uint32_t c = voxel_component[voxel];
    return c == kNoComponent ? SurfaceClass::kOther : components[c].surface_class;
  }
};

}  // namespace thermolio::analyze::segment
