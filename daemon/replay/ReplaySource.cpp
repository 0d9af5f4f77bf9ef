#include "daemon/replay/ReplaySource.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <optional>
#include <stdexcept>

#include "common/dds/Cdr.hpp"
#include "common/dds/TopicCatalogue.hpp"
#include "common/livox/DataPacket.hpp"
#include "common/mcap/McapReader.hpp"
#include "common/recording/RawTopics.hpp"

namespace thermolio::daemon {
namespace {

enum class Kind { kLidar, kImu, kThermal };

std::optional<Kind> kind_of(const std::string& topic) {
  if (topic == dds::topic_spec(dds::TopicId::RawLidar).name) return Kind::kLidar;
  if (topic == dds::topic_spec(dds::TopicId::RawImu).name) return Kind::kImu;
  if (topic == dds::topic_spec(dds::TopicId::RawThermal).name) return Kind::kThermal;
  return std::nullopt;
}

}  // namespace

ReplaySource::ReplaySource(ReplayConfig config, drivers::LidarCallbacks lidar, drivers::ThermalCallback thermal)
    : config_(std::move(config)), lidar_(std::move(lidar)), thermal_(std::move(thermal)) {
  if (!(config_.rate >= 0)) throw std::invalid_argument("replay rate must be >= 0");
  const mcap::McapReader reader(config_.path);  // throws McapError naming the file
  for (const auto& [id, channel] : reader.channels()) {
    const auto kind = kind_of(channel.topic);
    if (!kind || !recording::device_matches(channel, config_.device_id)) continue;
    (*kind == Kind::kLidar ? lidar_stream_ : *kind == Kind::kImu ? imu_stream_ : thermal_stream_).present = true;
  }
  if (!lidar_stream_.present && !imu_stream_.present && !thermal_stream_.present) {
    throw std::runtime_error(config_.path.string() + ": no raw sensor topic (raw/lidar, raw/imu, raw/thermal)" +
                             (config_.device_id.empty() ? "" : " of device '" + config_.device_id + "'") +
                             " to replay; record with --raw or thermolio-sim --record");
  }
}

ReplaySource::~ReplaySource() { stop(); }

void ReplaySource::start() {
  if (started_.exchange(true)) return;
  stop_ = false;
  finished_ = false;
  thread_ = std::thread([this] { run(); });
}

void ReplaySource::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  started_ = false;
}

bool ReplaySource::wait_finished(double timeout_s) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!finished_) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

void ReplaySource::run() {
  const mcap::McapReader reader(config_.path);
  std::map<uint16_t, Kind> kinds;
  for (const auto& [id, channel] : reader.channels()) {
    if (const auto kind = kind_of(channel.topic); kind && recording::device_matches(channel, config_.device_id)) {
      kinds.emplace(id, *kind);
    }
  }
  const auto wall_start = std::chrono::steady_clock::now();
  std::optional<uint64_t> first_log_ns;
  livox::DataPacket parsed;
  uint64_t index = 0;
  auto cursor = reader.messages();
  while (!stop_) {
    const mcap::MessageView* m = cursor.next();
    if (!m) break;
    ++index;
    const auto it = kinds.find(m->channel_id);
    if (it == kinds.end()) continue;
    if (config_.rate > 0) {
      if (!first_log_ns) first_log_ns = m->log_time_ns;
      const double offset_s = double(m->log_time_ns - std::min(*first_log_ns, m->log_time_ns)) * 1e-9 / config_.rate;
      const auto due = wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(offset_s));
      while (!stop_ && std::chrono::steady_clock::now() < due) {
        std::this_thread::sleep_until(std::min(due, std::chrono::steady_clock::now() + std::chrono::milliseconds(50)));
      }
    }
    while (!stop_ && backlogged_ && backlogged_()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    const std::span<const uint8_t> cdr = recording::message_bytes(*m);
    const std::string what = config_.path.string() + " message " + std::to_string(index);
    try {
      switch (it->second) {
        case Kind::kLidar: {
          const auto s = dds::decode_cdr<thermolio_msg_RawLidarPacket>(cdr, what);
          const auto bytes = dds::elements(s->packet);
          const std::string_view model = dds::view(s->sensor_model);
          try {
            livox::parse_data_packet({reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()},
                                     livox::point_interval_ns_of_model(model), parsed);
          } catch (const livox::ProtocolError& e) {
            throw std::invalid_argument(what + ": " + e.what());
          }
          drivers::LidarPacket p;
          p.host_receive_ns = s->receive_ns;
          p.host_stamp_ns = s->stamp_ns;
          p.host_stamp_mapped = true;
          p.device_stamp_ns = s->device_stamp_ns;
          p.sensor_model = model;
          p.bytes = std::span<const uint8_t>(bytes.data(), bytes.size());
          p.parsed = &parsed;
          ++lidar_stream_.received;
          if (parsed.header.data_type == static_cast<uint8_t>(livox::DataType::kImu)) {
            // An IMU packet recorded on raw/lidar (some hosts receive both on one port): deliver it as IMU.
            --lidar_stream_.received;
            ++imu_stream_.received;
            drivers::ImuReading r{p.host_receive_ns, p.host_stamp_ns, true, p.device_stamp_ns, *parsed.imu};
            if (lidar_.on_imu) lidar_.on_imu(r);
          } else if (lidar_.on_points) {
            lidar_.on_points(p);
          }
          break;
        }
        case Kind::kImu: {
          const auto s = dds::decode_cdr<thermolio_msg_RawImu>(cdr, what);
          drivers::ImuReading r;
          r.host_receive_ns = s->receive_ns;
          r.host_stamp_ns = s->stamp_ns;
          r.host_stamp_mapped = true;
          r.device_stamp_ns = s->device_stamp_ns;
          r.sample = {float(s->angular_velocity_rad_s.x), float(s->angular_velocity_rad_s.y),
                      float(s->angular_velocity_rad_s.z), float(s->linear_acceleration_g.x),
                      float(s->linear_acceleration_g.y), float(s->linear_acceleration_g.z)};
          ++imu_stream_.received;
          if (lidar_.on_imu) lidar_.on_imu(r);
          break;
        }
        case Kind::kThermal: {
          const recording::RawThermalView v = recording::decode_raw_thermal(cdr, what);
          const auto& s = v.sample;
          drivers::ThermalFrame f;
          f.host_receive_ns = s->receive_ns;
          f.host_stamp_ns = s->stamp_ns;
          f.host_stamp_mapped = true;
          f.device_stamp_ns = s->device_stamp_ns;
          f.frame_number = s->frame_number;
          f.width = s->width;
          f.height = s->height;
          f.pixel_format = dds::view(s->pixel_format);
          f.pixels.assign(v.pixels.begin(), v.pixels.end());
          ++thermal_stream_.received;
          if (thermal_) thermal_(std::move(f));
          break;
        }
      }
    } catch (const std::invalid_argument& e) {
      Stream& stream = it->second == Kind::kLidar ? lidar_stream_ : it->second == Kind::kImu ? imu_stream_ : thermal_stream_;
      if (stream.malformed++ == 0) spdlog::warn("replay: {} (skipped; further bad messages are only counted)", e.what());
    }
  }
  if (!cursor.error().empty()) {
    std::lock_guard lock(mutex_);
    error_ = cursor.error();
    spdlog::warn("replay: {} ends early: {}", config_.path.string(), error_);
  }
  if (!stop_) spdlog::info("replay of {} finished", config_.path.string());
  finished_ = true;
}

std::vector<drivers::SensorLinkStatus> ReplaySource::status() const {
  std::string ended;
  {
    std::lock_guard lock(mutex_);
    ended = error_;
  }
  const auto entry = [&](const char* name, const Stream& s) {
    drivers::SensorLinkStatus out;
    out.name = name;
    out.received = s.received.load();
    out.malformed = s.malformed.load();
    if (!s.present) {
      out.state = thermolio_msg_SENSOR_NOT_CONFIGURED;
      out.detail = "not in " + config_.path.filename().string();
    } else if (finished_) {
      out.state = thermolio_msg_SENSOR_CONNECTED;
      out.detail = "replay of " + config_.path.filename().string() + " finished" + (ended.empty() ? "" : " early: " + ended);
    } else if (started_) {
      out.state = thermolio_msg_SENSOR_STREAMING;
      out.detail = "replay of " + config_.path.filename().string();
    } else {
      out.state = thermolio_msg_SENSOR_CONNECTED;
      out.detail = "replay of " + config_.path.filename().string() + " ready";
    }
    return out;
  };
  return {entry("lidar", lidar_stream_), entry("imu", imu_stream_), entry("thermal", thermal_stream_)};
}

}  // namespace thermolio::daemon
