#pragma once
// The anomalies of a saved session's model as `thermolio-analyze anomalies` finds them, shared with `report`
// so that both list the same ones: every voxel of the map handed to common/anomaly's detector at the map's
// voxel size (the largest voxel_size_m of its records).
#include <span>

#include "common/anomaly/AnomalyDetector.hpp"
#include "common/fusion/VoxelRecord.hpp"

namespace thermolio::analyze {

struct SessionAnomalies {
  float voxel_size_m = 0;
  // Anomaly::voxel_indices index `records` as given.
  anomaly::DetectionResult result;
};

// The map's voxel edge: the largest voxel_size_m of the records (0 for none).
float map_voxel_size_m(std::span<const fusion::VoxelRecord> records);

// Throws std::invalid_argument when `records` is empty.
SessionAnomalies detect_session_anomalies(std::span<const fusion::VoxelRecord> records,
                                          const anomaly::AnomalyConfig& config);

}  // namespace thermolio::analyze
