#include "clients/analyze/session/AnomalyJson.hpp"

#include <string>

namespace thermolio::analyze {

nlohmann::json vec3_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json anomaly_json(const anomaly::Anomaly& a) {
  return {{"kind", std::string(anomaly::to_string(a.kind))},
          {"centroid_m", vec3_json(a.centroid_m)},
          {"extent_m", vec3_json(a.extent_m)},
          {"min_m", vec3_json(a.min_m)},
          {"max_m", vec3_json(a.max_m)},
          {"normal", vec3_json(a.normal)},
          {"area_m2", a.area_m2},
          {"length_m", a.length_m},
          {"width_m", a.width_m},
          {"delta_temperature_c", a.delta_temperature_c},
          {"peak_delta_temperature_c", a.peak_delta_temperature_c},
          {"background_c", a.background_c},
          {"noise_c", a.noise_c},
          {"edge_width_m", a.edge_width_m},
          {"confidence", a.confidence},
          {"voxels", a.voxels}};
}

}  // namespace thermolio::analyze
