#pragma once
// The rigs' DDS samples as the JSON of PROTOCOL.md: whole messages for the text frames, headers for the
// binary ones (whose payload is the sample's bytes, untouched). Pure functions; `source_ns` is the DDS source
// timestamp, `gateway_ns` when the gateway took the sample.
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "idl/thermolio.h"

namespace thermolio::view {

struct Stamps {
  std::int64_t source_ns = 0;
  std::int64_t gateway_ns = 0;
};

// "not started" -> "not_started": the enum words of the protocol.
std::string protocol_word(std::string_view text);

nlohmann::json pose_json(const thermolio_msg_Pose& pose, const Stamps& stamps);
nlohmann::json cloud_header(const thermolio_msg_Cloud& cloud, const Stamps& stamps);
nlohmann::json tile_header(const thermolio_msg_MapTile& tile, const Stamps& stamps);
nlohmann::json thermal_image_header(const thermolio_msg_ThermalImage& image, const Stamps& stamps);
nlohmann::json calibration_json(const thermolio_msg_Calibration& calibration);
nlohmann::json anomaly_json(const thermolio_msg_Anomaly& anomaly);
nlohmann::json transform_json(const thermolio_msg_Transform& transform);
std::string_view anomaly_kind_word(thermolio_msg_AnomalyKind kind);

}  // namespace thermolio::view
