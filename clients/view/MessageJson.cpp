#include "clients/view/MessageJson.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "common/dds/Message.hpp"
#include "common/status/HealthSnapshot.hpp"

namespace thermolio::view {
namespace {

nlohmann::json vector_json(const thermolio_msg_Vector3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }
nlohmann::json quaternion_json(const thermolio_msg_Quaternion& q) {
  return nlohmann::json::array({q.w, q.x, q.y, q.z});
}
void add_stamps(nlohmann::json& j, const Stamps& stamps) {
  j["source_ns"] = stamps.source_ns;
  j["gateway_ns"] = stamps.gateway_ns;
}

}  // namespace

std::string protocol_word(std::string_view text) {
  std::string out(text);
  std::replace(out.begin(), out.end(), ' ', '_');
  return out;
}

nlohmann::json transform_json(const thermolio_msg_Transform& t) {
  return {{"rotation", quaternion_json(t.rotation)}, {"translation_m", vector_json(t.translation_m)}};
}

nlohmann::json pose_json(const thermolio_msg_Pose& p, const Stamps& stamps) {
  nlohmann::json j{{"type", "pose"},
                   {"device_id", dds::view(p.device_id)},
                   {"stamp_ns", p.stamp_ns},
                   {"sequence", p.sequence_number},
                   {"frame_id", dds::view(p.frame_id)},
                   {"position_m", vector_json(p.position_m)},
                   {"orientation", quaternion_json(p.orientation)},
                   {"velocity_m_s", vector_json(p.velocity_m_s)},
                   {"status", protocol_word(status::to_string(p.status))},
                   {"stationary", p.stationary}};
  add_stamps(j, stamps);
  return j;
}

nlohmann::json cloud_header(const thermolio_msg_Cloud& c, const Stamps& stamps) {
  nlohmann::json j{{"type", "scan"},
                   {"device_id", dds::view(c.device_id)},
                   {"stamp_ns", c.stamp_ns},
                   {"sequence", c.sequence_number},
                   {"frame_id", dds::view(c.frame_id)},
                   {"point_count", c.point_count},
                   {"has_temperature", c.has_temperature},
                   {"body_to_world", transform_json(c.body_to_world)}};
  add_stamps(j, stamps);
  return j;
}

nlohmann::json tile_header(const thermolio_msg_MapTile& t, const Stamps& stamps) {
  nlohmann::json j{{"type", "tile"},
                   {"device_id", dds::view(t.device_id)},
                   {"session_id", dds::view(t.session_id)},
                   {"key", nlohmann::json::array({t.tile_ix, t.tile_iy, t.tile_iz})},
                   {"revision", t.revision},
                   {"stamp_ns", t.stamp_ns},
                   {"tile_size_m", t.tile_size_m},
                   {"voxel_size_m", t.voxel_size_m},
                   {"voxel_count", t.voxel_count}};
  add_stamps(j, stamps);
  return j;
}

nlohmann::json thermal_image_header(const thermolio_msg_ThermalImage& i, const Stamps& stamps) {
  nlohmann::json j{{"type", "thermal_image"},
                   {"device_id", dds::view(i.device_id)},
                   {"stamp_ns", i.stamp_ns},
                   {"frame_number", i.frame_number},
                   {"width", i.width},
                   {"height", i.height},
                   {"encoding", dds::view(i.encoding)},
                   {"min_temperature_c", i.min_temperature_c},
                   {"max_temperature_c", i.max_temperature_c}};
  add_stamps(j, stamps);
  return j;
}

nlohmann::json calibration_json(const thermolio_msg_Calibration& c) {
  const auto& cam = c.camera;
  return {{"type", "calibration"},
          {"device_id", dds::view(c.device_id)},
          {"stamp_ns", c.stamp_ns},
          {"version", dds::view(c.version)},
          {"camera",
           {{"width_px", cam.width_px},
            {"height_px", cam.height_px},
            {"fx_px", cam.fx_px},
            {"fy_px", cam.fy_px},
            {"cx_px", cam.cx_px},
            {"cy_px", cam.cy_px},
            {"distortion", nlohmann::json::array({cam.distortion[0], cam.distortion[1], cam.distortion[2],
                                                  cam.distortion[3], cam.distortion[4]})}}},
          {"lidar_to_camera", transform_json(c.lidar_to_camera)},
          {"lidar_to_imu", transform_json(c.lidar_to_imu)}};
}

std::string_view anomaly_kind_word(thermolio_msg_AnomalyKind kind) {
  switch (kind) {
    case thermolio_msg_ANOMALY_MOISTURE:
      return "moisture";
    case thermolio_msg_ANOMALY_CRACK:
      return "crack";
    case thermolio_msg_ANOMALY_DELAMINATION:
      return "delamination";
    case thermolio_msg_ANOMALY_THERMAL_BRIDGE:
      return "thermal_bridge";
    case thermolio_msg_ANOMALY_UNKNOWN:
      break;
  }
  return "unknown";
}

nlohmann::json anomaly_json(const thermolio_msg_Anomaly& a) {
  return {{"type", "anomaly"},
          {"device_id", dds::view(a.device_id)},
          {"anomaly_id", a.anomaly_id},
          {"session_id", dds::view(a.session_id)},
          {"first_seen_ns", a.first_seen_ns},
          {"last_seen_ns", a.last_seen_ns},
          {"kind", anomaly_kind_word(a.kind)},
          {"centroid_m", vector_json(a.centroid_m)},
          {"extent_m", vector_json(a.extent_m)},
          {"area_m2", a.area_m2},
          {"delta_temperature_c", a.delta_temperature_c},
          {"confidence", a.confidence},
          {"observations", a.observations}};
}

}  // namespace thermolio::view
