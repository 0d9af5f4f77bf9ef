#pragma once
// The raw/* messages (idl/thermolio.idl) of one sensor sample, for writing: the daemon's raw publisher and
// the simulator's recorder build them here, so that a live stream and a recording carry the same fields
// stamped the same way. The messages borrow the caller's strings and buffers (dds::borrow): they are valid
// while those live, and are meant to be written at once.
#include <cstdint>
#include <span>
#include <string>

#include "common/dds/Message.hpp"
#include "common/livox/DataPacket.hpp"

namespace thermolio::recording {

// The three stamps of every raw message: the sample on the host clock, on the device's clock, and when the
// host received it.
struct RawStamps {
  std::int64_t stamp_ns = 0;
  std::int64_t device_stamp_ns = 0;
  std::int64_t receive_ns = 0;
};

// One Livox UDP datagram as received.
thermolio_msg_RawLidarPacket raw_lidar_message(const std::string& device_id, const RawStamps& stamps,
                                               const std::string& sensor_model,
                                               std::span<const std::uint8_t> packet);

// One IMU sample in the Livox's units (rad/s, g).
thermolio_msg_RawImu raw_imu_message(const std::string& device_id, const RawStamps& stamps,
                                     const livox::ImuSample& sample);

// One thermal frame, row-major width x height DN (stamps.stamp_ns: the exposure).
thermolio_msg_RawThermalFrame raw_thermal_message(const std::string& device_id, const RawStamps& stamps,
                                                  std::uint64_t frame_number, std::uint32_t width,
                                                  std::uint32_t height, const std::string& pixel_format,
                                                  std::span<const std::uint16_t> pixels);

}  // namespace thermolio::recording
