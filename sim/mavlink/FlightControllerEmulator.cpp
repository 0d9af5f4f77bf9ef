#include "sim/mavlink/FlightControllerEmulator.hpp"

#include <sys/prctl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "common/mavlink/MavlinkFrame.hpp"
#include "common/mavlink/MavlinkMessages.hpp"

namespace thermolio::sim {
namespace {

using Clock = std::chrono::steady_clock;

std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

constexpr double kG = 9.80665;  // m/s^2 per g (the sources measure in g, as Livox sends)

const FlightControllerConfig& validated(const FlightControllerConfig& c) {
  validate(c);
  return c;
}

}  // namespace

void validate(const FlightControllerConfig& config, const std::string& where) { config::validate_keys(config, where); }

FlightControllerEmulator::FlightControllerEmulator(const FlightControllerConfig& config, ImuSource& imu)
    : config_(validated(config)), imu_(imu), boot_steady_(Clock::now()), boot_realtime_ns_(realtime_ns()) {
  target_ = net::ipv4_address(config_.target_address, config_.target_port);
}

FlightControllerEmulator::~FlightControllerEmulator() { stop(); }

void FlightControllerEmulator::start() {
  if (thread_.joinable()) return;
  socket_ = net::UdpSocket(config_.bind_address, config_.bind_port);
  stop_requested_ = false;
  thread_ = std::thread([this] { run(); });
}

void FlightControllerEmulator::stop() {
  stop_requested_ = true;
  if (thread_.joinable()) thread_.join();
  socket_ = net::UdpSocket();
}

std::uint16_t FlightControllerEmulator::port() const { return socket_.port(); }

FlightControllerCounters FlightControllerEmulator::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

double FlightControllerEmulator::now_true_s() const {
  return std::chrono::duration<double>(Clock::now() - boot_steady_).count();
}

std::int64_t FlightControllerEmulator::fc_time_ns(double true_s) const {
  return std::llround((true_s * (1.0 + config_.clock_drift_ppm * 1e-6) + config_.boot_offset_s) * 1e9);
}

std::int64_t FlightControllerEmulator::true_realtime_ns(std::int64_t fc_ns) const {
  const double true_s = (fc_ns * 1e-9 - config_.boot_offset_s) / (1.0 + config_.clock_drift_ppm * 1e-6);
  return boot_realtime_ns_ + std::llround(true_s * 1e9);
}

void FlightControllerEmulator::send(const std::vector<std::byte>& frame) {
  const bool ok = socket_.send_to(target_, frame);
  if (!ok) {
    std::lock_guard lock(mutex_);
    ++counters_.send_failures;
  }
}

void FlightControllerEmulator::answer(std::span<const std::byte> datagram, const sockaddr_in& from,
                                      std::int64_t receive_fc_ns) {
  const mavlink::DatagramFrames d = mavlink::parse_datagram(datagram);
  {
    std::lock_guard lock(mutex_);
    counters_.malformed_received += d.bad_checksum + d.malformed;
  }
  for (const mavlink::Frame& f : d.frames) {
    if (f.message_id != mavlink::Timesync::kId) continue;  // a companion's heartbeat and the like
    mavlink::Timesync request;
    try {
      request = mavlink::decode<mavlink::Timesync>(f.payload);
    } catch (const mavlink::MessageError&) {
      std::lock_guard lock(mutex_);
      ++counters_.malformed_received;
      continue;
    }
    if (!request.is_request()) continue;
    // As PX4 answers: our time in tc1, the request's ts1 echoed, back to whoever asked.
    mavlink::Timesync reply;
    reply.tc1_ns = receive_fc_ns;
    reply.ts1_ns = request.ts1_ns;
    reply.target_system = f.system_id;
    reply.target_component = f.component_id;
    const auto bytes = mavlink::frame_v2(reply, sequence_++, config_.system_id, config_.component_id);
    if (socket_.send_to(from, bytes)) {
      std::lock_guard lock(mutex_);
      ++counters_.timesync_answered;
    }
  }
}

void FlightControllerEmulator::run() {
  prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);
  const double imu_period_s = 1.0 / config_.imu_rate_hz;
  // IMU ticks on the true time grid from boot, as the LiDAR's do.
  std::uint64_t next_imu = static_cast<std::uint64_t>(std::ceil(now_true_s() / imu_period_s));
  double next_heartbeat_s = now_true_s(), next_system_time_s = now_true_s();
  std::array<std::byte, 2048> buffer{};
  const bool highres = config_.imu_message == "highres_imu";
  while (!stop_requested_) {
    const double t = now_true_s();
    while (static_cast<double>(next_imu) * imu_period_s <= t) {
      const double tick_s = static_cast<double>(next_imu) * imu_period_s;
      const livox::ImuSample s = imu_.sample(tick_s);
      const std::int64_t fc_ns = fc_time_ns(tick_s);
      std::vector<std::byte> frame;
      if (highres) {
        mavlink::HighresImu m;
        m.time_usec = static_cast<std::uint64_t>(fc_ns / 1000);
        m.acc_m_s2 = {static_cast<float>(s.acc_x_g * kG), static_cast<float>(s.acc_y_g * kG),
                      static_cast<float>(s.acc_z_g * kG)};
        m.gyro_rad_s = {s.gyro_x_rad_s, s.gyro_y_rad_s, s.gyro_z_rad_s};
        m.temperature_c = 35.0f;
        m.fields_updated = mavlink::HighresImu::kAccAndGyro | 0x1000;
        frame = mavlink::frame_v2(m, sequence_++, config_.system_id, config_.component_id);
      } else {
        mavlink::ScaledImu m;
        m.time_boot_ms = static_cast<std::uint32_t>(fc_ns / 1'000'000);
        const auto clamp16 = [](double v) { return static_cast<std::int16_t>(std::clamp(std::lround(v), -32768L, 32767L)); };
        m.acc_mg = {clamp16(s.acc_x_g * 1000), clamp16(s.acc_y_g * 1000), clamp16(s.acc_z_g * 1000)};
        m.gyro_mrad_s = {clamp16(s.gyro_x_rad_s * 1000), clamp16(s.gyro_y_rad_s * 1000), clamp16(s.gyro_z_rad_s * 1000)};
        frame = mavlink::frame_v2(m, sequence_++, config_.system_id, config_.component_id);
      }
      send(frame);
      {
        std::lock_guard lock(mutex_);
        ++counters_.imu_sent;
      }
      ++next_imu;
    }
    if (t >= next_heartbeat_s) {
      mavlink::Heartbeat hb;
      hb.type = 2;        // quadrotor
      hb.autopilot = 12;  // PX4
      hb.base_mode = 81;
      hb.system_status = 4;  // active
      send(mavlink::frame_v2(hb, sequence_++, config_.system_id, config_.component_id));
      {
        std::lock_guard lock(mutex_);
        ++counters_.heartbeats_sent;
      }
      next_heartbeat_s += config_.heartbeat_period_s;
    }
    if (t >= next_system_time_s) {
      mavlink::SystemTime st;
      st.time_unix_usec = static_cast<std::uint64_t>(realtime_ns() / 1000);  // the FC's GPS-set Unix time
      st.time_boot_ms = static_cast<std::uint32_t>(fc_time_ns(t) / 1'000'000);
      send(mavlink::frame_v2(st, sequence_++, config_.system_id, config_.component_id));
      next_system_time_s += config_.system_time_period_s;
    }
    const double next_s = std::min({static_cast<double>(next_imu) * imu_period_s, next_heartbeat_s, next_system_time_s});
    const int wait_ms = std::max(0, static_cast<int>(std::floor((next_s - now_true_s()) * 1000.0)));
    if (const auto d = socket_.receive(buffer, wait_ms)) {
      answer(std::span<const std::byte>(buffer.data(), d->size), d->from, fc_time_ns(now_true_s()));
    } else if (wait_ms == 0) {
      // Due within the millisecond: wait it out finely instead of spinning through receive().
      const auto until = boot_steady_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(next_s));
      std::this_thread::sleep_until(until);
    }
  }
}

}  // namespace thermolio::sim
