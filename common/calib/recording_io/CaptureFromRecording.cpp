#include "common/calib/recording_io/CaptureFromRecording.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <limits>
#include <map>
#include <opencv2/core.hpp>
#include <optional>

#include "common/dds/Cdr.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/livox/DataPacket.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/recording/RawTopics.hpp"
#include "common/radiometry/RadiometricModel.hpp"

namespace thermolio::calib {
namespace {

enum class Kind { kLidar, kThermal };

}  // namespace

StaticCapture capture_from_recording(const std::string& path, const radiometry::RadiometricParameters& radiometry,
                                     const CaptureConfig& config) {
  config.validate();
  const radiometry::RadiometricModel model(radiometry);
  const mcap::McapReader reader(path);  // throws McapError naming the file
  const auto lidar_channels = recording::topic_channels(reader, dds::TopicId::RawLidar, config.device_id);
  const auto thermal_channels = recording::topic_channels(reader, dds::TopicId::RawThermal, config.device_id);
  const std::string of_device = config.device_id.empty() ? "" : " of device '" + config.device_id + "'";
  if (lidar_channels.empty()) throw CaptureError(path + ": no raw/lidar channel" + of_device + " (record with --raw)");
  if (thermal_channels.empty()) throw CaptureError(path + ": no raw/thermal channel" + of_device + " (record with --raw)");
  const auto refuse_several = [&](const std::set<std::uint16_t>& channels, const char* topic) {
    if (const auto devices = recording::several_devices(reader, channels, config.device_id))
      throw CaptureError(path + ": " + topic + " of " + *devices + " (choose one with the device id)");
  };
  refuse_several(lidar_channels, "raw/lidar");
  refuse_several(thermal_channels, "raw/thermal");
  std::map<std::uint16_t, Kind> kinds;
  for (const std::uint16_t id : lidar_channels) kinds.emplace(id, Kind::kLidar);
  for (const std::uint16_t id : thermal_channels) kinds.emplace(id, Kind::kThermal);

  const std::uint64_t first_ns = reader.statistics().message_start_time_ns;
  const auto window_begin = std::int64_t(first_ns) + std::llround(config.start_s * 1e9);
  const auto window_end = window_begin + std::llround(config.duration_s * 1e9);
  const double min_range2 = config.min_range_m * config.min_range_m;
  const double max_range2 = config.max_range_m * config.max_range_m;

  StaticCapture capture;
  capture.source = path;
  capture.start_ns = window_begin;
  capture.end_ns = window_end;
  cv::Mat1d dn_sum;
  std::int64_t lidar_first_ns = std::numeric_limits<std::int64_t>::max(), lidar_last_ns = 0;
  std::size_t malformed = 0, index = 0;
  livox::DataPacket parsed;
  auto cursor = reader.messages();
  while (const mcap::MessageView* m = cursor.next()) {
    ++index;
    const auto it = kinds.find(m->channel_id);
    if (it == kinds.end()) continue;
    const auto log_ns = std::int64_t(m->log_time_ns);
    if (log_ns < window_begin) continue;
    if (log_ns >= window_end) break;  // file order is log-time order
    const std::span<const uint8_t> cdr = recording::message_bytes(*m);
    const std::string what = path + " message " + std::to_string(index);
    try {
      if (it->second == Kind::kLidar) {
        const auto s = dds::decode_cdr<thermolio_msg_RawLidarPacket>(cdr, what);
        const auto bytes = dds::elements(s->packet);
        livox::parse_data_packet({reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()},
                                 livox::point_interval_ns_of_model(dds::view(s->sensor_model)), parsed);
        if (parsed.header.data_type == static_cast<uint8_t>(livox::DataType::kImu)) continue;
        lidar_first_ns = std::min(lidar_first_ns, log_ns);
        lidar_last_ns = std::max(lidar_last_ns, log_ns);
        for (const livox::LidarPoint& p : parsed.points) {
          const Eigen::Vector3f x(p.x_m, p.y_m, p.z_m);
          const double r2 = x.squaredNorm();
          if (!(r2 >= min_range2 && r2 <= max_range2)) continue;
          capture.points_lidar_m.push_back(x);
          capture.reflectivity.push_back(float(p.reflectivity));
        }
      } else {
        const recording::RawThermalView frame = recording::decode_raw_thermal(cdr, what);
        const auto& px = frame.pixels;
        if (dn_sum.empty()) dn_sum = cv::Mat1d::zeros(int(frame.height), int(frame.width));
        if (dn_sum.cols != int(frame.width) || dn_sum.rows != int(frame.height)) {
          throw CaptureError(what + ": a " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                             " frame among " + std::to_string(dn_sum.cols) + "x" + std::to_string(dn_sum.rows) +
                             " frames (one camera per capture: select it with the device id)");
        }
        for (int v = 0; v < dn_sum.rows; ++v) {
          double* row = dn_sum[v];
          const std::uint16_t* in = px.data() + std::size_t(v) * dn_sum.cols;
          for (int u = 0; u < dn_sum.cols; ++u) row[u] += in[u];
        }
        ++capture.frames;
      }
    } catch (const std::invalid_argument& e) {
      if (malformed++ == 0) spdlog::warn("capture: {} (skipped; further bad messages are only counted)", e.what());
    } catch (const livox::ProtocolError& e) {
      if (malformed++ == 0) spdlog::warn("capture: {}: {} (skipped)", what, e.what());
    }
  }
  if (!cursor.error().empty()) spdlog::warn("capture: {} ends early: {}", path, cursor.error());
  if (malformed > 0) spdlog::warn("capture: {} malformed messages skipped", malformed);

  const std::string window = " in the window " + std::to_string(config.start_s) + " .. " +
                             std::to_string(config.start_s + config.duration_s) + " s";
  if (capture.points_lidar_m.empty()) throw CaptureError(path + ": no LiDAR points" + of_device + window);
  if (capture.frames == 0) throw CaptureError(path + ": no thermal frames" + of_device + window);
  capture.lidar_duration_s = double(lidar_last_ns - lidar_first_ns) * 1e-9;
  if (capture.lidar_duration_s < config.min_lidar_span_s) {
    throw CaptureError(path + ": LiDAR data span only " + std::to_string(capture.lidar_duration_s) + " s" + window +
                       " (at least " + std::to_string(config.min_lidar_span_s) + " s needed)");
  }
  if (int(capture.frames) < config.min_thermal_frames) {
    throw CaptureError(path + ": only " + std::to_string(capture.frames) + " thermal frames" + window + " (at least " +
                       std::to_string(config.min_thermal_frames) + " needed)");
  }
  dn_sum.convertTo(capture.mean_dn, CV_32F, 1.0 / double(capture.frames));
  // Blackbody-equivalent temperature per pixel; a DN outside the model's table (a dead or saturated pixel)
  // becomes NaN, which the edge detector skips.
  capture.temperature_c.create(capture.mean_dn.size());
  for (int v = 0; v < capture.mean_dn.rows; ++v) {
    for (int u = 0; u < capture.mean_dn.cols; ++u) {
      try {
        capture.temperature_c(v, u) = float(model.temperature_from_dn(capture.mean_dn(v, u)));
      } catch (const std::out_of_range&) {
        capture.temperature_c(v, u) = std::numeric_limits<float>::quiet_NaN();
      }
    }
  }
  return capture;
}

}  // namespace thermolio::calib
