#pragma once
// What the anomaly detection reads of a map voxel, and the one conversion from the map's own record
// (fusion::VoxelRecord, a plain struct: no link to the fusion library), shared by the daemon's live
// detection and thermolio-analyze.
#include <Eigen/Core>
#include <cstdint>

#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::anomaly {

struct SurfaceVoxel {
  Eigen::Vector3f position_m = Eigen::Vector3f::Zero();
  float temperature_c = 0;
  float temperature_std_c = 0;
  std::uint32_t observations = 1;
  // Mean quality weight of its observations (fusion::VoxelRecord weight_sum / observations; 1: unknown): the
  // fusion's own rating of incidence, range, image border and motion blur.
  float mean_weight = 1.0f;

  friend bool operator==(const SurfaceVoxel&, const SurfaceVoxel&) = default;
};

inline SurfaceVoxel surface_voxel(const fusion::VoxelRecord& r) {
  return {r.position_m, r.temperature_c, r.temperature_std_c, r.observations,
          r.observations > 0 ? r.weight_sum / static_cast<float>(r.observations) : 1.0f};
}

}  // namespace thermolio::anomaly
