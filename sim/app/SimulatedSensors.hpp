#pragma once
// The simulated rig's three measuring sources, built the same way for the live run, the MCAP run and the
// benchmark, so that one set of options and seed gives the same points, IMU samples and frames everywhere.
// Not movable (the sources refer to the world and to each other): build it in place.
#include <memory>

#include "sim/app/BlackbodyCamera.hpp"
#include "sim/app/LivoxSetup.hpp"
#include "sim/app/SceneLidarSource.hpp"
#include "sim/app/SimOptions.hpp"
#include "sim/app/ThermalRenderer.hpp"
#include "sim/app/TrajectoryImuSource.hpp"

namespace thermolio::sim {

// The imager of the options (NETD, bits, FPN, drift, seed) for the rig's camera size.
ThermalImagerConfig imager_config(const SimOptions& options, const camera::CameraIntrinsics& intrinsics);
// The camera's edge integration of a run (SimOptions::thermal_edge_integration).
EdgeSupersamplerConfig edge_config(const SimOptions& options);

struct SimulatedSensors {
  SimulatedSensors(const SimulatedWorld& world, const SimOptions& options);
  SimulatedSensors(const SimulatedSensors&) = delete;
  SimulatedSensors& operator=(const SimulatedSensors&) = delete;

  LivoxSetup livox;
  SceneLidarSource points;
  TrajectoryImuSource imu;
  ThermalRenderer thermal;
  // Blackbody mode: the camera's frames come from here instead of `thermal` (null otherwise).
  std::unique_ptr<BlackbodyCamera> blackbody;
  // The camera's frame at run time t_s: the blackbody's in blackbody mode, else the scene's.
  void render_thermal(double t_s, std::span<std::uint16_t> pixels) {
    if (blackbody) blackbody->render(t_s, pixels);
    else thermal.render(t_s, pixels);
  }
  // The IMU source the Livox device sends (null for a Mid-70, or unless --imu is builtin).
  ImuSource* livox_imu() { return livox.imu == ImuMode::kBuiltin ? &imu : nullptr; }
  // The external IMU's source (--imu external), sampled at the body origin; null otherwise.
  ImuSource* external_imu() { return livox.imu == ImuMode::kExternal ? &imu : nullptr; }
};

}  // namespace thermolio::sim
