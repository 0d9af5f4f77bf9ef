#pragma once
// What livox::LivoxLioPipeline runs with: lio::LioPipelineConfig's keys (the daemon's lio.*) and the unit the
// Livox sends acceleration in.
#include <string>

#include "common/lio/LioPipelineConfig.hpp"
#include "common/lio/LioTypes.hpp"

namespace thermolio::livox {

struct LivoxLioPipelineConfig : lio::LioPipelineConfig {
  // Not a key. Livox sends acceleration in g; this is the unit 'g', not the local gravity (the estimator
  // estimates that).
  double imu_g_m_s2 = lio::kStandardGravityMS2;

  // As lio::LioPipelineConfig's, and imu_g_m_s2 > 0.
  void validate(const std::string& where = "lio") const;
};

}  // namespace thermolio::livox
