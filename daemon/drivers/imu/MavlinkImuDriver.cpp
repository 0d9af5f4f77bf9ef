#include "daemon/drivers/imu/MavlinkImuDriver.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "common/mavlink/MavlinkFrame.hpp"
#include "common/mavlink/MavlinkMessages.hpp"
#include "common/net/UdpSocket.hpp"
#include "common/timesync/ClockSync.hpp"
#include "daemon/drivers/lidar/TimestampGapCounter.hpp"

namespace thermolio::drivers {
namespace {

constexpr double kG = 9.80665;
constexpr int kPollMs = 20;
constexpr std::size_t kTimesyncKeep = 30;  // answers the best round trip is taken from

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

std::string ms_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f ms", s * 1e3);
  return text;
}

const MavlinkImuConfig& validated(const MavlinkImuConfig& c) {
  validate(c);
  return c;
}

}  // namespace

void validate(const MavlinkImuConfig& config, const std::string& where) {
  config::validate_keys(config, where);
  timesync::validate(config.clock_sync, where + ".clock_sync");
}

struct MavlinkImuDriver::Impl {
  Impl(const MavlinkImuConfig& c, std::function<void(const ImuReading&)> cb)
      : config(validated(c)), on_imu(std::move(cb)), gaps(1e9 / config.imu_rate_hz, config.max_gap_s * 1e9) {
    status.name = "imu";
  }

  MavlinkImuConfig config;
  std::function<void(const ImuReading&)> on_imu;
  net::UdpSocket socket;
  std::thread thread;
  std::atomic<bool> stop_requested{false};

  // ---- receive-thread state ----
  std::optional<sockaddr_in> fc_address;
  std::uint8_t fc_system = 0, fc_component = 0;
  bool highres_seen = false;
  std::optional<timesync::ClockSync> sync;
  TimestampGapCounter gaps;
  std::int64_t next_timesync_ns = 0;
  std::uint8_t sequence = 0;
  std::deque<std::pair<double, double>> timesync_answers;  // (round trip s, offset s)

  // ---- shared with status() ----
  mutable std::mutex mutex;
  bool running = false;
  SensorLinkStatus status;
  std::string reason = "not started";
  std::int64_t last_message_ns = 0, last_imu_ns = 0;  // steady
  bool lost = false, ever_heard = false;
  MavlinkTimesyncFigures figures;

  void count_malformed(int n) {
    if (n <= 0) return;
    std::lock_guard lock(mutex);
    status.malformed += static_cast<std::uint64_t>(n);
  }

  void deliver(std::int64_t fc_ns, const livox::ImuSample& sample, std::int64_t receive_ns) {
    const std::uint64_t missing = gaps.observe(fc_ns);
    if (!sync) sync.emplace(config.clock_sync);
    sync->add(fc_ns, receive_ns);
    ImuReading out;
    set_stamps(out, receive_ns, fc_ns, sync->to_host(fc_ns));
    out.sample = sample;
    {
      std::lock_guard lock(mutex);
      ++status.received;
      status.dropped += missing;
      last_imu_ns = steady_ns();
      status.sync_offset_s = sync->offset_s();
      status.sync_drift_ppm = sync->drift_ppm();
      status.sync_residual_s = sync->residual_s();
      figures.stream_offset_s = sync->offset_s();
    }
    if (on_imu) on_imu(out);
  }

  void on_timesync(const mavlink::Timesync& answer, std::int64_t receive_ns) {
    // Our request carried our CLOCK_REALTIME in ts1; the FC answered with its own time in tc1.
    const double round_trip_s = (receive_ns - answer.ts1_ns) * 1e-9;
    if (round_trip_s < 0 || round_trip_s > 5.0) return;  // not an answer to one of ours
    const double offset_s = (0.5 * (static_cast<double>(answer.ts1_ns) + static_cast<double>(receive_ns)) -
                             static_cast<double>(answer.tc1_ns)) * 1e-9;
    timesync_answers.emplace_back(round_trip_s, offset_s);
    if (timesync_answers.size() > kTimesyncKeep) timesync_answers.pop_front();
    auto best = timesync_answers.front();
    for (const auto& a : timesync_answers) best = a.first < best.first ? a : best;
    std::lock_guard lock(mutex);
    ++figures.answers;
    figures.round_trip_s = best.first;
    figures.offset_s = best.second;
  }

  void on_datagram(const net::ReceivedDatagram& d, std::span<const std::byte> bytes) {
    const mavlink::DatagramFrames frames = mavlink::parse_datagram(bytes);
    count_malformed(frames.bad_checksum + frames.malformed);
    if ((frames.bad_checksum + frames.malformed) > 0 && !frames.first_problem.empty()) {
      spdlog::debug("MavlinkImu: {} from {}", frames.first_problem, net::endpoint_string(d.from));
    }
    for (const mavlink::Frame& f : frames.frames) {
      if (config.system_id != 0 && f.system_id != config.system_id) continue;
      if (!fc_address && f.message_id == mavlink::Heartbeat::kId) {
        mavlink::Heartbeat hb;
        try {
          hb = mavlink::decode<mavlink::Heartbeat>(f.payload);
        } catch (const mavlink::MessageError&) {
          count_malformed(1);
          continue;
        }
        if (hb.autopilot == 8) continue;  // MAV_AUTOPILOT_INVALID: a GCS or a companion, not a flight controller
        fc_address = d.from;
        fc_system = f.system_id;
        fc_component = f.component_id;
        std::lock_guard lock(mutex);
        reason = "flight controller " + std::to_string(f.system_id) + "/" + std::to_string(f.component_id) +
                 " (autopilot " + std::string(hb.autopilot == 12 ? "PX4" : hb.autopilot == 3 ? "ArduPilot" : std::to_string(hb.autopilot)) +
                 ") at " + net::endpoint_string(d.from);
      }
      if (fc_address && (f.system_id != fc_system)) continue;
      {
        std::lock_guard lock(mutex);
        last_message_ns = steady_ns();
        if (lost) {
          lost = false;
          ++status.reconnects;
        }
        ever_heard = true;
      }
      try {
        if (f.message_id == mavlink::HighresImu::kId && config.imu_message != "scaled_imu") {
          const auto m = mavlink::decode<mavlink::HighresImu>(f.payload);
          if ((m.fields_updated & mavlink::HighresImu::kAccAndGyro) != mavlink::HighresImu::kAccAndGyro &&
              m.fields_updated != 0) {
            continue;  // a message that updates only the magnetometer or the baro: no new IMU sample
          }
          highres_seen = true;
          livox::ImuSample s;
          s.acc_x_g = static_cast<float>(m.acc_m_s2[0] / kG);
          s.acc_y_g = static_cast<float>(m.acc_m_s2[1] / kG);
          s.acc_z_g = static_cast<float>(m.acc_m_s2[2] / kG);
          s.gyro_x_rad_s = m.gyro_rad_s[0];
          s.gyro_y_rad_s = m.gyro_rad_s[1];
          s.gyro_z_rad_s = m.gyro_rad_s[2];
          deliver(static_cast<std::int64_t>(m.time_usec) * 1000, s, d.receive_realtime_ns);
        } else if (f.message_id == mavlink::ScaledImu::kId && config.imu_message != "highres_imu" &&
                   !(config.imu_message == "auto" && highres_seen)) {
          const auto m = mavlink::decode<mavlink::ScaledImu>(f.payload);
          livox::ImuSample s;
          s.acc_x_g = static_cast<float>(m.acc_mg[0] * 1e-3);
          s.acc_y_g = static_cast<float>(m.acc_mg[1] * 1e-3);
          s.acc_z_g = static_cast<float>(m.acc_mg[2] * 1e-3);
          s.gyro_x_rad_s = static_cast<float>(m.gyro_mrad_s[0] * 1e-3);
          s.gyro_y_rad_s = static_cast<float>(m.gyro_mrad_s[1] * 1e-3);
          s.gyro_z_rad_s = static_cast<float>(m.gyro_mrad_s[2] * 1e-3);
          deliver(static_cast<std::int64_t>(m.time_boot_ms) * 1'000'000, s, d.receive_realtime_ns);
        } else if (f.message_id == mavlink::Timesync::kId) {
          const auto m = mavlink::decode<mavlink::Timesync>(f.payload);
          if (!m.is_request()) on_timesync(m, d.receive_realtime_ns);
        }
      } catch (const mavlink::MessageError&) {
        count_malformed(1);
      }
    }
  }

  void send_timesync() {
    mavlink::Timesync request;
    request.tc1_ns = 0;
    request.ts1_ns = realtime_ns();
    request.target_system = fc_system;
    request.target_component = fc_component;
    socket.send_to(*fc_address, mavlink::frame_v2(request, sequence++, config.own_system_id, config.own_component_id));
  }

  void check_link() {
    const std::int64_t now = steady_ns();
    std::lock_guard lock(mutex);
    if (ever_heard && !lost && now - last_message_ns > static_cast<std::int64_t>(config.lost_after_s * 1e9)) {
      lost = true;
      reason = "no MAVLink message for " + std::to_string(config.lost_after_s) + " s; waiting for the flight controller";
      fc_address.reset();  // found again by its next heartbeat (maybe at another address)
      sync.reset();        // it may have rebooted: its clock starts again
      gaps.forget();
      timesync_answers.clear();
    }
  }

  void loop() {
    std::array<std::byte, 4096> buffer{};
    while (!stop_requested) {
      pollfd fd{socket.fd(), POLLIN, 0};
      if (::poll(&fd, 1, kPollMs) > 0) {
        for (int i = 0; i < 256; ++i) {
          const auto d = socket.receive(buffer);
          if (!d) break;
          if (d->truncated) {
            count_malformed(1);
            continue;
          }
          on_datagram(*d, std::span<const std::byte>(buffer.data(), d->size));
        }
      }
      const std::int64_t now = steady_ns();
      if (fc_address && config.timesync_period_s > 0 && now >= next_timesync_ns) {
        send_timesync();
        next_timesync_ns = now + static_cast<std::int64_t>(config.timesync_period_s * 1e9);
      }
      check_link();
    }
  }
};

MavlinkImuDriver::MavlinkImuDriver(const MavlinkImuConfig& config, std::function<void(const ImuReading&)> on_imu)
    : impl_(std::make_unique<Impl>(config, std::move(on_imu))) {}

MavlinkImuDriver::~MavlinkImuDriver() { stop(); }

void MavlinkImuDriver::start() {
  Impl& d = *impl_;
  if (d.thread.joinable()) return;
  d.socket = net::UdpSocket(d.config.listen_address, d.config.listen_port, {.non_blocking = true});
  {
    std::lock_guard lock(d.mutex);
    d.running = true;
    d.reason = "listening for a flight controller's MAVLink on " + d.config.listen_address + ":" +
               std::to_string(d.socket.port());
  }
  d.stop_requested = false;
  d.thread = std::thread([&d] { d.loop(); });
}

void MavlinkImuDriver::stop() {
  Impl& d = *impl_;
  d.stop_requested = true;
  if (d.thread.joinable()) d.thread.join();
  std::lock_guard lock(d.mutex);
  d.running = false;
}

std::uint16_t MavlinkImuDriver::port() const { return impl_->socket.port(); }

MavlinkTimesyncFigures MavlinkImuDriver::timesync() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->figures;
}

std::vector<SensorLinkStatus> MavlinkImuDriver::status() const {
  const Impl& d = *impl_;
  const std::int64_t now = steady_ns();
  std::lock_guard lock(d.mutex);
  SensorLinkStatus s = d.status;
  std::string detail = d.reason;
  if (!d.running) {
    s.state = thermolio_msg_SENSOR_NOT_CONFIGURED;
  } else if (d.lost) {
    s.state = thermolio_msg_SENSOR_LOST;
  } else if (!d.ever_heard) {
    s.state = thermolio_msg_SENSOR_SEARCHING;
  } else if (d.last_imu_ns == 0) {
    s.state = thermolio_msg_SENSOR_CONNECTED;
    detail += "; no IMU message yet (stream HIGHRES_IMU or SCALED_IMU to this port)";
  } else {
    s.state = now - d.last_imu_ns > static_cast<std::int64_t>(d.config.stall_timeout_s * 1e9) ? thermolio_msg_SENSOR_STALLED
                                                                                              : thermolio_msg_SENSOR_STREAMING;
  }
  if (d.figures.answers > 0) {
    detail += "; TIMESYNC offset " + ms_text(d.figures.offset_s) + " (round trip " + ms_text(d.figures.round_trip_s) +
              ")";
    if (d.figures.stream_offset_s != 0) {
      detail += ", stream mapping differs by " + ms_text(d.figures.stream_offset_s - d.figures.offset_s);
    }
  }
  s.detail = detail;
  return {s};
}

}  // namespace thermolio::drivers
