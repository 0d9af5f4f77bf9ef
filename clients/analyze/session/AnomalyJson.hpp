#pragma once
// One anomaly as the analysis commands write it (`anomalies --json`, `merge`'s anomalies.json): where it is,
// its size, its temperatures, its kind and confidence. The commands add their own keys (an id, the views
// that saw it) to this one object, so every file names the same quantity the same way.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "common/anomaly/Anomaly.hpp"

namespace thermolio::analyze {

nlohmann::json vec3_json(const Eigen::Vector3d& v);  // [x, y, z]

// Keys: kind, centroid_m, extent_m, min_m, max_m, normal, area_m2, length_m, width_m, delta_temperature_c,
// peak_delta_temperature_c, background_c, noise_c, edge_width_m, confidence, voxels.
nlohmann::json anomaly_json(const anomaly::Anomaly& a);

}  // namespace thermolio::analyze
