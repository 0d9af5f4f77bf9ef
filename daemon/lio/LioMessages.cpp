#include "daemon/lio/LioMessages.hpp"

#include "common/dds/Message.hpp"

namespace thermolio::daemon {

thermolio_msg_LioStatus to_message(lio::LioStatus status) {
  switch (status) {
    case lio::LioStatus::NotStarted: return thermolio_msg_LIO_NOT_STARTED;
    case lio::LioStatus::Initialising: return thermolio_msg_LIO_INITIALISING;
    case lio::LioStatus::Tracking: return thermolio_msg_LIO_TRACKING;
    case lio::LioStatus::Degenerate: return thermolio_msg_LIO_DEGENERATE;
    case lio::LioStatus::Diverged: return thermolio_msg_LIO_DIVERGED;
  }
  return thermolio_msg_LIO_NOT_STARTED;
}

thermolio_msg_Transform transform_of(const lio::LioState& state) {
  const Eigen::Quaterniond q = state.R_world_body.normalized();
  thermolio_msg_Transform t{};
  t.rotation = {q.w(), q.x(), q.y(), q.z()};
  t.translation_m = {state.p_world_body_m.x(), state.p_world_body_m.y(), state.p_world_body_m.z()};
  return t;
}

thermolio_msg_Pose pose_message(const lio::LioState& state, const std::string& device_id, const std::string& frame_id,
                                uint64_t sequence_number) {
  thermolio_msg_Pose m{};
  m.device_id = dds::borrow(device_id);
  m.stamp_ns = state.stamp_ns;
  m.sequence_number = sequence_number;
  m.frame_id = dds::borrow(frame_id);
  const thermolio_msg_Transform t = transform_of(state);
  m.position_m = t.translation_m;
  m.orientation = t.rotation;
  m.velocity_m_s = {state.v_world_m_s.x(), state.v_world_m_s.y(), state.v_world_m_s.z()};
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) m.covariance[r * 6 + c] = state.covariance_rot_pos(r, c);
  }
  m.status = to_message(state.status);
  m.stationary = state.stationary;
  return m;
}

thermolio_msg_Cloud cloud_message(const lio::LioState& state, const codec::ThermalCloud& cloud,
                                  const std::vector<std::uint8_t>& draco, const std::string& device_id,
                                  const std::string& frame_id, uint64_t sequence_number) {
  thermolio_msg_Cloud m{};
  m.device_id = dds::borrow(device_id);
  m.stamp_ns = state.stamp_ns;
  m.sequence_number = sequence_number;
  m.frame_id = dds::borrow(frame_id);
  m.body_to_world = transform_of(state);
  m.point_count = static_cast<uint32_t>(cloud.size());
  m.has_temperature = cloud.has_temperature();
  m.has_point_time = cloud.has_time();
  m.draco = dds::borrow_sequence<dds_sequence_octet>(std::span(draco));
  return m;
}

codec::ThermalCloud cloud_of(const lio::ScanResult& result) {
  codec::ThermalCloud cloud;
  const std::size_t n = result.world_points_m.size();
  const bool has_intensity = result.intensity.size() == n;
  const bool has_time = result.point_time_s.size() == n;
  cloud.position_m.reserve(n);
  if (has_intensity) cloud.intensity.reserve(n);
  if (has_time) cloud.time_s.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = result.world_points_m[i];
    if (!p.allFinite()) continue;
    cloud.position_m.push_back({p.x(), p.y(), p.z()});
    if (has_intensity) cloud.intensity.push_back(result.intensity[i]);
    if (has_time) cloud.time_s.push_back(result.point_time_s[i]);
  }
  return cloud;
}

}  // namespace thermolio::daemon
