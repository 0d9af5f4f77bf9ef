#include "common/dds/TopicCatalogue.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "idl/thermolio.h"

namespace thermolio::dds {
namespace {

QosSpec qos(Reliability reliability, Durability durability, int32_t depth) {
  QosSpec q;
  q.reliability = reliability;
  q.durability = durability;
  q.history_depth = depth;
  return q;
}
QosSpec best_effort(int32_t depth) { return qos(Reliability::BestEffort, Durability::Volatile, depth); }
// Late joiners get the last sample of every instance.
QosSpec latched() { return qos(Reliability::Reliable, Durability::TransientLocal, 1); }
QosSpec reliable_stream(int32_t depth) { return qos(Reliability::Reliable, Durability::Volatile, depth); }

QosSpec with_deadline(QosSpec q, double s) {
  q.deadline_s = s;
  return q;
}
QosSpec with_lease(QosSpec q, double s) {
  q.liveliness_lease_s = s;
  return q;
}

const std::array<TopicSpec, 12>& catalogue() {
  static const std::array<TopicSpec, 12> topics{{
      {TopicId::Pose, "pose", "thermolio/pose", "thermolio::msg::Pose", &thermolio_msg_Pose_desc,
       with_deadline(best_effort(1), 1.0),
       "stamp, position, quaternion, velocity, covariance, LIO status", false},
      {TopicId::Cloud, "cloud", "thermolio/cloud", "thermolio::msg::Cloud", &thermolio_msg_Cloud_desc,
       best_effort(2), "one scan in the world frame: Draco bytes (xyz, degC, intensity), stamp, pose", false},
      {TopicId::MapTile, "map_tile", "thermolio/map_tile", "thermolio::msg::MapTile", &thermolio_msg_MapTile_desc,
       latched(), "map tile keyed by device, session, tile index: Draco voxels with temperature stats", false},
      {TopicId::ThermalImage, "thermal_image", "thermolio/thermal_image", "thermolio::msg::ThermalImage",
       &thermolio_msg_ThermalImage_desc, best_effort(1), "preview frame (compressed), min/max degC, stamp", false},
      {TopicId::Health, "health", "thermolio/health", "thermolio::msg::Health", &thermolio_msg_Health_desc,
       with_deadline(with_lease(latched(), 3.0), 3.0),
       "per-sensor state, rates, drops, sync residual, CPU, memory, disk, queues, LIO state", false},
      {TopicId::Calibration, "calibration", "thermolio/calibration", "thermolio::msg::Calibration",
       &thermolio_msg_Calibration_desc, latched(),
       "rig calibration in force: intrinsics, distortion, extrinsics, radiometric K and B, time offsets", false},
      {TopicId::Command, "command", "thermolio/command", "thermolio::msg::Command", &thermolio_msg_Command_desc,
       reliable_stream(0), "request id, verb, arguments", false},
      {TopicId::CommandReply, "command_reply", "thermolio/command_reply", "thermolio::msg::CommandReply",
       &thermolio_msg_CommandReply_desc, reliable_stream(0), "request id, ok, error text, result", false},
      {TopicId::Anomaly, "anomaly", "thermolio/anomaly", "thermolio::msg::Anomaly", &thermolio_msg_Anomaly_desc,
       latched(), "thermal anomaly clusters: centroid, extent, delta T, kind, persistence", false},
      {TopicId::RawLidar, "raw/lidar", "thermolio/raw/lidar", "thermolio::msg::RawLidarPacket",
       &thermolio_msg_RawLidarPacket_desc, reliable_stream(0), "Livox UDP data packets as received", true},
      {TopicId::RawImu, "raw/imu", "thermolio/raw/imu", "thermolio::msg::RawImu", &thermolio_msg_RawImu_desc,
       reliable_stream(0), "IMU samples as received (gyro rad/s, acceleration in g)", true},
      {TopicId::RawThermal, "raw/thermal", "thermolio/raw/thermal", "thermolio::msg::RawThermalFrame",
       &thermolio_msg_RawThermalFrame_desc, reliable_stream(0), "thermal frames as received (16-bit DN)", true},
  }};
  return topics;
}

}  // namespace

std::span<const TopicSpec> topic_catalogue() { return catalogue(); }

const TopicSpec& topic_spec(TopicId id) {
  for (const auto& spec : catalogue()) {
    if (spec.id == id) return spec;
  }
  throw std::logic_error("topic_spec: TopicId " + std::to_string(static_cast<int>(id)) + " is not catalogued");
}

const TopicSpec* find_topic(std::string_view name) {
  for (const auto& spec : catalogue()) {
    if (spec.short_name == name || spec.name == name) return &spec;
  }
  return nullptr;
}

}  // namespace thermolio::dds
