#pragma once
// DDS samples as a rig would publish them, built in memory for the gateway's tests (the strings and bytes
// they point at live in the holder, as dds::borrow needs).
#include <cstdint>
#include <string>
#include <vector>

#include "common/dds/Message.hpp"
#include "common/fusion/TileCodec.hpp"

namespace thermolio::view::test {

struct TileSample {
  std::string device_id = "rig-a", session_id = "s1";
  std::vector<std::uint8_t> draco;
  thermolio_msg_MapTile msg{};

  TileSample(std::int32_t ix, std::int32_t iy, std::int32_t iz, std::uint64_t revision,
             const std::vector<fusion::VoxelRecord>& voxels, std::int64_t stamp_ns = 1'000'000'000,
             std::string device = "rig-a", std::string session = "s1")
      : device_id(std::move(device)), session_id(std::move(session)) {
    draco = fusion::encode_tile(voxels, stamp_ns);
    msg.device_id = dds::borrow(device_id);
    msg.session_id = dds::borrow(session_id);
    msg.tile_ix = ix;
    msg.tile_iy = iy;
    msg.tile_iz = iz;
    msg.stamp_ns = stamp_ns;
    msg.revision = revision;
    msg.tile_size_m = 4.0f;
    msg.voxel_size_m = 0.02f;
    msg.voxel_count = static_cast<std::uint32_t>(voxels.size());
    msg.draco = dds::borrow_sequence<dds_sequence_octet>(std::span(draco));
  }
  TileSample(const TileSample&) = delete;
};

inline std::vector<fusion::VoxelRecord> wall_voxels(float x0, int n, float temperature_c) {
  std::vector<fusion::VoxelRecord> out;
  for (int i = 0; i < n; ++i) {
    fusion::VoxelRecord v;
    v.position_m = {x0 + 0.02f * float(i), 1.0f + 0.01f * float(i % 7), 0.5f};
    v.temperature_c = temperature_c + 0.1f * float(i % 5);
    v.temperature_std_c = 0.2f;
    v.temperature_min_c = v.temperature_c - 0.3f;
    v.temperature_max_c = v.temperature_c + 0.3f;
    v.observations = 3 + std::uint32_t(i % 4);
    v.first_ns = 1'000'000'000;
    v.last_ns = 1'000'000'000;
    v.voxel_size_m = 0.02f;
    out.push_back(v);
  }
  return out;
}

struct PoseSample {
  std::string device_id, frame_id = "world";
  thermolio_msg_Pose msg{};
  PoseSample(std::string device, double x, double y, double z) : device_id(std::move(device)) {
    msg.device_id = dds::borrow(device_id);
    msg.frame_id = dds::borrow(frame_id);
    msg.position_m = {x, y, z};
    msg.orientation = {1, 0, 0, 0};
    msg.status = thermolio_msg_LIO_TRACKING;
    msg.stamp_ns = 2'000'000'000;
  }
};

struct HealthSample {
  std::string device_id, site = "bridge", version = "1.2", hash = "abc", state = "running";
  std::string lidar = "lidar", detail = "avia, sampling";
  thermolio_msg_SensorHealth sensor{};
  thermolio_msg_Health msg{};
  explicit HealthSample(std::string device) : device_id(std::move(device)) {
    sensor.name = dds::borrow(lidar);
    sensor.state = thermolio_msg_SENSOR_NOT_CONFIGURED;
    sensor.detail = dds::borrow(detail);
    sensor.rate_hz = 2500;
    sensor.received = 10;
    sensor.dropped = 2;
    msg.device_id = dds::borrow(device_id);
    msg.site = dds::borrow(site);
    msg.software_version = dds::borrow(version);
    msg.config_hash = dds::borrow(hash);
    msg.state = dds::borrow(state);
    msg.cpu_percent = 42;
    msg.lio_status = thermolio_msg_LIO_NOT_STARTED;
    msg.sensors = dds::borrow_sequence<dds_sequence_thermolio_msg_SensorHealth>(std::span(&sensor, 1));
  }
  HealthSample(const HealthSample&) = delete;
};

}  // namespace thermolio::view::test
