#include "common/calib/online/OnlineRefinementConfig.hpp"

namespace thermolio::calib {

void OnlineRefinementConfig::validate(const std::string& where) const {
  config::validate_keys(*this, where);
  const std::string prefix = where.empty() ? "" : where + ".";
  lidar_edges.validate(prefix + "lidar_edges");
  thermal_edges.validate(prefix + "thermal_edges");
  solver.validate(prefix + "solver");
  for (std::size_t i = 1; i < match_radius_px.size(); ++i) {
    if (match_radius_px[i] > match_radius_px[i - 1])
      config::refuse(where, "match_radius_px", match_radius_px, "must not grow from stage to stage");
  }
  if (match_radius_px.empty())
    config::refuse(where, "match_radius_px", match_radius_px, "must list a radius");
  if (min_views > window_views) {
    config::refuse(where, "min_views", min_views,
                   "must be at most window_views (" + std::to_string(window_views) + ")");
  }
}

}  // namespace thermolio::calib
