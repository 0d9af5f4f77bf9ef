#include "sim/app/SimulatedSensors.hpp"

namespace thermolio::sim {
namespace {

SceneLidarSourceConfig lidar_config(const SimOptions& o) {
  SceneLidarSourceConfig c;
  c.range_noise_m = o.lidar_range_noise_m;
  c.seed = o.seed;
  return c;
}

ImuNoiseModelConfig imu_config(const SimOptions& o) {
  ImuNoiseModelConfig c;
  c.seed = o.seed * 31 + 1;  // every noise source its own stream, all from --seed
  return c;
}

}  // namespace

ThermalImagerConfig imager_config(const SimOptions& o, const camera::CameraIntrinsics& intrinsics) {
  ThermalImagerConfig c;
  c.width_px = intrinsics.width_px;
  c.height_px = intrinsics.height_px;
  c.netd_mk = o.thermal_netd_mk;
  c.bits = o.thermal_pixel_format == "Mono14" ? 14 : 16;
  c.fpn_sigma_dn = o.thermal_fpn_sigma_dn;
  c.offset_drift_dn_per_min = o.thermal_offset_drift_dn_per_min;
  c.seed = o.seed * 7919 + 3;
  return c;
}

EdgeSupersamplerConfig edge_config(const SimOptions& o) {
  EdgeSupersamplerConfig c;
  c.enabled = o.thermal_edge_integration;
  return c;
}

SimulatedSensors::SimulatedSensors(const SimulatedWorld& world, const SimOptions& o)
    : livox(livox_setup(o)),
      points(world, livox.pattern, lidar_config(o)),
      imu(world, imu_config(o)),
      thermal(world, imager_config(o, world.rig().camera.intrinsics), edge_config(o)) {
  if (o.blackbody.enabled() && o.thermal_frame_rate_hz > 0) {
    // The same imager as the scene's camera (size, NETD, FPN, drift, seed): only what it looks at differs.
    blackbody = std::make_unique<BlackbodyCamera>(o.blackbody, imager_config(o, world.rig().camera.intrinsics),
                                                  1.0 / o.thermal_frame_rate_hz);
  }
}

}  // namespace thermolio::sim
