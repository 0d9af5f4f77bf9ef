#pragma once
// The Avia's built-in IMU on a simulated run: the trajectory's exact angular velocity and specific force at
// the IMU (the body frame), through the MEMS noise model, in the units Livox sends (rad/s, g).
#include "sim/app/SimulatedWorld.hpp"
#include "sim/livox/EmulatedSources.hpp"
#include "sim/sensors/ImuNoiseModel.hpp"

namespace thermolio::sim {

class TrajectoryImuSource final : public ImuSource {
 public:
  TrajectoryImuSource(const SimulatedWorld& world, const ImuNoiseModelConfig& noise = {});
  // Times must increase (the noise model's biases walk forward); the first call is at t = 0.
  livox::ImuSample sample(double t_s) override;
  const ImuNoiseModel& noise() const { return noise_; }

 private:
  const SimulatedWorld& world_;
  ImuNoiseModel noise_;
  double last_t_s_ = -1;
};

}  // namespace thermolio::sim
