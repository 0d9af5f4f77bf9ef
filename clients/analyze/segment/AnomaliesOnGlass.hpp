#pragma once
// Offline, the segmentation knows where the windows are, which the anomaly detector cannot see in the
// temperatures alone (a pane that mirrors the sky only partly has soft edges, like a defect): an anomaly most
// of whose voxels lie on a window component is set aside, since what the camera saw there is a reflection,
// not the pane's own temperature. `anomalies` and `report` both apply it, so they list the same anomalies.
#include <cstddef>

#include "clients/analyze/segment/Segmentation.hpp"
#include "common/anomaly/AnomalyDetector.hpp"

namespace thermolio::analyze::segment {

// Moves the anomalies on glass from result.anomalies to result.set_aside; returns how many. The anomalies'
// voxel indices must index the voxels `segmentation` was made of.
std::size_t set_aside_anomalies_on_glass(anomaly::DetectionResult& result, const Segmentation& segmentation);

}  // namespace thermolio::analyze::segment
