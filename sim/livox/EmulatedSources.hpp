#pragma once
// What the Livox device emulator measures: the simulator implements these two interfaces (ray casting a
// scene, an IMU noise model on a trajectory); tests use the analytic sources of AnalyticSources.hpp.
//
// Both must be deterministic functions of their arguments (a shot index, a time) for the live emulator and
// the simulator's as-fast-as-possible mode to produce the same bytes: the live mode asks only for the
// packets it sends, from wherever the host connected. ImuSource::sample is called with strictly increasing
// times, every tick from power-on (also while no host listens), so a sequential noise model stays in step.
#include <cstdint>
#include <span>

#include "common/livox/DataPacket.hpp"

namespace thermolio::sim {

// One return of one laser shot in the LiDAR frame (x forward, y left, z up), or no return at all (the
// device then sends a zero point, as real Livox devices do).
struct EmulatedReturn {
  bool hit = false;
  float x_m = 0, y_m = 0, z_m = 0;
  std::uint8_t reflectivity = 0;
  std::uint8_t tag = 0;  // Livox tag bits (noise confidence); 0 = a normal point
};

class LidarPointSource {
 public:
  virtual ~LidarPointSource() = default;
  // Returns of the shots first_shot_index .. first_shot_index + out.size() / returns_per_shot - 1:
  // out[i * returns_per_shot + r] is return r (0 first/strongest, 1 second) of shot first_shot_index + i.
  // returns_per_shot is 1, or 2 for the dual-return data types 4 and 5.
  virtual void fill(std::uint64_t first_shot_index, std::size_t returns_per_shot,
                    std::span<EmulatedReturn> out) = 0;
};

class ImuSource {
 public:
  virtual ~ImuSource() = default;
  // The measurement at t_s seconds of true time since the device powered on (rad/s and g, as Livox sends).
  virtual livox::ImuSample sample(double t_s) = 0;
};

}  // namespace thermolio::sim
