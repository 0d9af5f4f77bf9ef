#pragma once
// The two ways thermolio-sim runs:
//   record_run  as fast as possible: the raw sensor streams (the exact Livox datagrams the emulator would
//               send, IMU samples, GigE frames' DN) straight into an MCAP file, stamped on the simulated
//               host clock, with the ground truth in a folder beside it. Same options, same bytes.
//   live_run    real time on the wire: the Livox SDK1 emulator over UDP and the GigE Vision camera through
//               Aravis, for the daemon's real drivers.
#include <atomic>
#include <cstdint>

#include "sim/app/SimOptions.hpp"

namespace thermolio::sim {

struct RecordReport {
  std::uint64_t lidar_packets = 0;       // recorded
  std::uint64_t lidar_packets_lost = 0;  // --lidar-packet-loss: made-up losses, not recorded
  std::uint64_t imu_samples = 0;
  std::uint64_t thermal_frames = 0;
  std::uint64_t truth_poses = 0;
  std::uint64_t file_bytes = 0;
  double simulated_s = 0;
  double wall_s = 0;
  double cpu_s = 0;  // process CPU time of the run
};

// Throws (naming the file or option) on bad input or an I/O error.
RecordReport record_run(const SimOptions& options);

// Runs until `stop` becomes true or options.duration_s (> 0) has passed; returns the process exit code.
int live_run(const SimOptions& options, const std::atomic<bool>& stop);

}  // namespace thermolio::sim
