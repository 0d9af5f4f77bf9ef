#pragma once
// The paper's rig (Table 1), the nominal rig the simulator starts from (sim/app simulated_rig() puts the
// simulated lens, the imager's true K and B and the chosen LiDAR into it): a 640x512 LWIR camera with a
// 88.5 x 73.2 deg FoV beside a Livox Avia. The numbers and where they come from: sim/rig/README.md.
#include "common/rig/RigCalibration.hpp"

namespace thermolio::sim {

rig::RigCalibration default_rig();

}  // namespace thermolio::sim
