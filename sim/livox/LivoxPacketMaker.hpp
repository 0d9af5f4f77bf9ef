#pragma once
// The emulator's packets, made synchronously: point packet n and IMU packet m as a device configured so
// would send them. The live emulator sends exactly these; the simulator's as-fast-as-possible mode calls the
// same functions for n = 0, 1, ... and so records the same bytes (same sources, same config -> same bytes).
//
// Timing (true time t counted from power-on, in seconds):
//   shot k fires at t = k / shot_rate_hz; point packet n holds shots n*F .. n*F + F - 1 (F = firings per
//   packet of the data type: 100, 96 or 48) and carries the first shot's device stamp; the device can send
//   it once its last shot has fired (packet_ready_time_s). IMU packet m is sampled at t = m / imu_rate_hz.
//   device_ns = round((t * 1e9) * (1 + drift_ppm * 1e-6) + offset_s * 1e9), timestamp type 0.
// Not thread-safe (it reuses scratch buffers and calls the sources): one owner.
#include <cstdint>
#include <vector>

#include "common/livox/ByteOrder.hpp"
#include "common/livox/DataPacket.hpp"
#include "sim/livox/EmulatedSources.hpp"
#include "sim/livox/LivoxDeviceModel.hpp"
#include "sim/livox/LivoxEmulatorConfig.hpp"

namespace thermolio::sim {

class LivoxPacketMaker {
 public:
  // imu may be null (a Mid-70, or IMU not emulated): imu_packet() then throws std::logic_error.
  // Throws std::invalid_argument for a config validate() refuses.
  LivoxPacketMaker(const LivoxEmulatorConfig& config, LidarPointSource& points, ImuSource* imu);

  const LivoxDeviceModel& model() const { return model_; }
  double shot_rate_hz() const { return shot_rate_hz_; }
  std::size_t shots_per_packet() const { return layout_.firings; }
  std::size_t returns_per_shot() const { return layout_.returns; }
  bool has_imu_source() const { return imu_ != nullptr; }

  double shot_time_s(std::uint64_t shot_index) const;
  double packet_first_shot_time_s(std::uint64_t packet_index) const;
  double packet_ready_time_s(std::uint64_t packet_index) const;  // time of its last shot
  double imu_time_s(std::uint64_t imu_index) const;
  // The first packet whose shots all fire at or after t_s.
  std::uint64_t first_packet_at_or_after(double t_s) const;

  // Device clock <-> true time.
  std::int64_t device_time_ns(double true_time_s) const;
  double true_time_s(std::int64_t device_ns) const;

  // Point packet n of the configured data type; the header's status code is status_code.
  livox::Bytes point_packet(std::uint64_t packet_index, std::uint32_t status_code);
  // IMU packet m (data type 6), sampling the ImuSource at imu_time_s(m).
  livox::Bytes imu_packet(std::uint64_t imu_index, std::uint32_t status_code);

 private:
  livox::DataPacketHeader header(std::int64_t device_ns, std::uint8_t data_type, std::uint32_t status) const;

  LivoxEmulatorConfig config_;
  LivoxDeviceModel model_;
  livox::DataTypeLayout layout_;
  double shot_rate_hz_;
  LidarPointSource& points_;
  ImuSource* imu_;
  std::vector<EmulatedReturn> returns_;
  std::vector<livox::CartesianSample> cartesian_;
  std::vector<livox::SphericalSample> spherical_;
};

}  // namespace thermolio::sim
