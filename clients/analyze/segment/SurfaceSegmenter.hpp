#pragma once
// Splits a thermal voxel map into structural components: ground, walls, windows, columns and piers,
// stairs, ramps, canopies, decks, railings, other. Single-threaded, no I/O; the command around it is
// clients/analyze/SegmentCommand.cpp.
//
// Stages (each a file of this folder):
//   VoxelCells      voxels into cells of cell_size_m; a normal per cell from its 27-cell neighbourhood
//   PclRegions      the ground plane (RANSAC among near-horizontal cells at the lowest well-supported
//                   level), then region growing (PCL) of the other cells into smooth regions
//   StructureRules  each region's plane, tilt, extent and height above the ground, then the rules:
//                   overhead slabs (canopy, deck), slopes (ramp, slab stair), flights of treads one rise
//                   apart with their landing, the small faces inside a structure's box (risers, edges),
//                   tall wide vertical regions (walls) and what stands on their plane (jambs), compact
//                   tall objects under a slab (columns), thin bars above a deck (railing), the rest other
//   WindowFinder    cold rectangles in each wall's plane (glass mirrors the sky)
//   ComponentStats  per component: voxels, area, box, temperature statistics and hot and cold spots
#include <span>

#include "clients/analyze/segment/SegmenterConfig.hpp"
#include "clients/analyze/segment/Segmentation.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze::segment {

class SurfaceSegmenter {
 public:
  explicit SurfaceSegmenter(const SegmenterConfig& config = {}) : config_(config) {}

  // Throws std::invalid_argument for a config out of its keys' ranges or whose ranges contradict
  // each other (step_min_rise_m above step_max_rise_m).
  Segmentation segment(std::span<const fusion::VoxelRecord> voxels) const;

 private:
  SegmenterConfig config_;
};

}  // namespace thermolio::analyze::segment
