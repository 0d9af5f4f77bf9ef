#include "sim/livox/LivoxEmulator.hpp"

#include <pthread.h>
#include <sys/prctl.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <utility>

#include "common/livox/Commands.hpp"
#include "sim/livox/PacketLoss.hpp"

namespace thermolio::sim {
namespace {

using livox::Frame;

constexpr int kMaxCommandWaitMs = 50;  // how often the command thread looks at stop/broadcast/timeout

std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + ts.tv_nsec * 1e-9;
}

// An ack of the request's set and id carrying only a return code: for commands the device does not
// implement or refuses.
Frame return_code_ack(const Frame& request, std::uint8_t code) {
  Frame ack;
  ack.packet_type = livox::PacketType::kAck;
  ack.seq = request.seq;
  ack.cmd_set = request.cmd_set;
  ack.cmd_id = request.cmd_id;
  ack.data.push_back(static_cast<std::byte>(code));
  return ack;
}

}  // namespace

LivoxEmulator::LivoxEmulator(const LivoxEmulatorConfig& config, LidarPointSource& points, ImuSource* imu)
    : config_(config),
      maker_(config, points, imu),
      model_has_imu_(maker_.model().has_imu && imu != nullptr),
      power_on_steady_(Clock::now()),
      power_on_realtime_ns_(realtime_ns()),
      status_code_(config.status_code) {
  net::ipv4_address(config_.bind_address, 0);  // refuse a bad address now, not in start()
  net::ipv4_address(config_.broadcast_address, 0);
}

LivoxEmulator::~LivoxEmulator() { stop(); }

double LivoxEmulator::now_true_s() const {
  return std::chrono::duration<double>(Clock::now() - power_on_steady_).count();
}

void LivoxEmulator::start() {
  std::lock_guard lock(mutex_);
  if (running_) return;
  command_socket_ =
      net::UdpSocket(config_.bind_address, bound_command_port_ ? bound_command_port_ : config_.command_port);
  command_socket_.enable_broadcast();
  bound_command_port_ = command_socket_.port();
  data_socket_ = net::UdpSocket(config_.bind_address, 0);
  host_.reset();
  sampling_ = imu_push_ = false;
  counters_.send_thread_cpu_s = 0;
  stop_requested_ = false;
  running_ = true;
  command_thread_ = std::thread([this] { command_loop(); });
  send_thread_ = std::thread([this] { send_loop(); });
}

void LivoxEmulator::stop() {
  {
    std::lock_guard lock(mutex_);
    if (!running_) return;
    stop_requested_ = true;
  }
  wake_.notify_all();
  command_thread_.join();
  send_thread_.join();
  std::lock_guard lock(mutex_);
  command_socket_ = net::UdpSocket();
  data_socket_ = net::UdpSocket();
  host_.reset();
  sampling_ = imu_push_ = false;
  running_ = false;
}

std::uint16_t LivoxEmulator::command_port() const {
  std::lock_guard lock(mutex_);
  return bound_command_port_;
}

std::optional<LivoxHostLink> LivoxEmulator::connected_host() const {
  std::lock_guard lock(mutex_);
  return host_;
}

bool LivoxEmulator::sampling() const {
  std::lock_guard lock(mutex_);
  return sampling_;
}

bool LivoxEmulator::imu_push_enabled() const {
  std::lock_guard lock(mutex_);
  return imu_push_;
}

LivoxEmulatorCounters LivoxEmulator::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

std::vector<livox::Bytes> LivoxEmulator::sent_point_packets() const {
  std::lock_guard lock(mutex_);
  return sent_points_;
}

std::vector<livox::Bytes> LivoxEmulator::sent_imu_packets() const {
  std::lock_guard lock(mutex_);
  return sent_imu_;
}

std::int64_t LivoxEmulator::true_realtime_ns(std::int64_t device_ns) const {
  return power_on_realtime_ns_ + std::llround(maker_.true_time_s(device_ns) * 1e9);
}

void LivoxEmulator::set_status_code(std::uint32_t status_code) {
  std::lock_guard lock(mutex_);
  status_code_ = status_code;
  if (host_ && status_code != 0 && command_socket_.is_open()) {
    const livox::Bytes push = livox::encode_message(livox::AbnormalStatusPush{status_code}, 0);
    if (!command_socket_.send_to(host_cmd_address_, push)) ++counters_.send_failures;
  }
}

void LivoxEmulator::drop_host_locked() {
  host_.reset();
  sampling_ = false;
  imu_push_ = false;
}

void LivoxEmulator::reply(const Frame& ack) {
  // Called with mutex_ held.
  if (!command_socket_.send_to(host_cmd_address_, livox::encode_frame(ack))) ++counters_.send_failures;
}

void LivoxEmulator::command_loop() {
  std::array<std::byte, 2048> buffer{};
  const sockaddr_in broadcast_to = net::ipv4_address(config_.broadcast_address, config_.broadcast_port);
  const livox::Bytes broadcast = livox::encode_message(
      livox::BroadcastMessage{config_.broadcast_code, static_cast<std::uint8_t>(config_.device_type), 0}, 0);
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config_.broadcast_period_s));
  const auto timeout =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(config_.heartbeat_timeout_s));
  Clock::time_point next_broadcast = Clock::now();
  while (!stop_requested_) {
    const Clock::time_point now = Clock::now();
    Clock::time_point next_event = now + std::chrono::milliseconds(kMaxCommandWaitMs);
    {
      std::lock_guard lock(mutex_);
      if (host_ && now - host_last_heard_ > timeout) {
        drop_host_locked();
        ++counters_.hosts_dropped_by_timeout;
        next_broadcast = now;
      }
      if (!host_) {
        if (now >= next_broadcast) {
          if (command_socket_.send_to(broadcast_to, broadcast)) {
            ++counters_.broadcasts_sent;
          } else {
            ++counters_.send_failures;
          }
          next_broadcast = now + period;
        }
        next_event = std::min(next_event, next_broadcast);
      } else {
        next_event = std::min(next_event, host_last_heard_ + timeout);
      }
    }
    const auto wait_ms = std::max<long>(
        0, static_cast<long>(std::chrono::duration_cast<std::chrono::milliseconds>(next_event - Clock::now()).count()));
    const auto d = command_socket_.receive(buffer, static_cast<int>(wait_ms));
    if (d) handle_command(std::span<const std::byte>(buffer.data(), d->size), d->from);
  }
}

void LivoxEmulator::handle_command(std::span<const std::byte> datagram, const sockaddr_in& from) {
  const livox::FrameResult decoded = livox::try_decode_frame(datagram);
  std::lock_guard lock(mutex_);
  // Hosts send commands (packet type 0), but the handshake comes as type 1 from the Livox SDK (see
  // livox::HandshakeRequest): a device answers it either way.
  if (!decoded.ok() || (decoded.frame->packet_type != livox::PacketType::kCommand &&
                        !livox::frame_is<livox::HandshakeRequest>(*decoded.frame))) {
    ++counters_.malformed_commands;
    return;
  }
  const Frame& frame = *decoded.frame;
  ++counters_.commands_received;
  const std::string from_ip = net::ip_string(from);
  try {
    if (livox::frame_is<livox::HandshakeRequest>(frame)) {
      const auto request = livox::from_frame<livox::HandshakeRequest>(frame);
      const std::string host_ip = std::to_string(request.host_ip[0]) + "." + std::to_string(request.host_ip[1]) +
                                  "." + std::to_string(request.host_ip[2]) + "." + std::to_string(request.host_ip[3]);
      if (host_ && host_->host_ip != host_ip) {
        // Another host owns the device: refuse, answering where the request came from.
        const livox::Bytes refusal = livox::encode_frame(return_code_ack(frame, 1));
        if (!command_socket_.send_to(from, refusal)) ++counters_.send_failures;
        return;
      }
      host_ = LivoxHostLink{host_ip, request.data_port, request.cmd_port, request.imu_port};
      host_cmd_address_ = request.cmd_port ? net::ipv4_address(host_ip, request.cmd_port) : from;
      host_data_address_ = net::ipv4_address(host_ip, request.data_port);
      host_imu_address_ = net::ipv4_address(host_ip, request.imu_port ? request.imu_port : request.data_port);
      host_last_heard_ = Clock::now();
      sampling_ = imu_push_ = false;
      ++counters_.handshakes;
      reply(livox::to_frame(livox::HandshakeAck{0}, frame.seq));
      return;
    }
    if (!host_ || from_ip != host_->host_ip) {
      ++counters_.commands_ignored;  // a real device answers only its host
      return;
    }
    host_last_heard_ = Clock::now();
    if (livox::frame_is<livox::HeartbeatRequest>(frame)) {
      livox::from_frame<livox::HeartbeatRequest>(frame);
      const double t = now_true_s();
      if (t < config_.startup_s) {
        const auto progress = static_cast<std::uint32_t>(std::clamp(100.0 * t / config_.startup_s, 0.0, 99.0));
        reply(livox::to_frame(livox::HeartbeatAck{0, 0, 0, progress}, frame.seq));
      } else {
        reply(livox::to_frame(livox::HeartbeatAck{0, 1, 0, status_code_}, frame.seq));
      }
    } else if (livox::frame_is<livox::StartStopSamplingRequest>(frame)) {
      const bool start = livox::from_frame<livox::StartStopSamplingRequest>(frame).start;
      if (start && now_true_s() < config_.startup_s) {
        ++counters_.refused_while_initialising;
        reply(return_code_ack(frame, 1));
        return;
      }
      sampling_ = start;
      reply(livox::to_frame(livox::StartStopSamplingAck{0}, frame.seq));
    } else if (livox::frame_is<livox::SetImuPushFrequencyRequest>(frame)) {
      const auto request = livox::from_frame<livox::SetImuPushFrequencyRequest>(frame);
      const bool valid = request.frequency == livox::kImuPushOff || request.frequency == livox::kImuPush200Hz;
      if (!model_has_imu_ || !valid) {
        reply(return_code_ack(frame, 1));
      } else {
        imu_push_ = request.frequency == livox::kImuPush200Hz;
        reply(livox::to_frame(livox::SetImuPushFrequencyAck{0}, frame.seq));
      }
    } else if (livox::frame_is<livox::GetImuPushFrequencyRequest>(frame)) {
      livox::from_frame<livox::GetImuPushFrequencyRequest>(frame);
      reply(livox::to_frame(
          livox::GetImuPushFrequencyAck{0, imu_push_ ? livox::kImuPush200Hz : livox::kImuPushOff}, frame.seq));
    } else if (livox::frame_is<livox::CoordinateSystemRequest>(frame)) {
      // The coordinate system follows from the configured data type; switching it at run time is not
      // emulated, so only the one the device already sends is accepted.
      const auto request = livox::from_frame<livox::CoordinateSystemRequest>(frame);
      const std::uint8_t sent = config_.data_type % 2 == 0 ? livox::kCoordinatesCartesian : livox::kCoordinatesSpherical;
      reply(return_code_ack(frame, request.value == sent ? 0 : 1));
    } else if (livox::frame_is<livox::SetReturnModeRequest>(frame)) {
      // Single return (first or strongest: one surface per shot here) with data types 0..3, dual with 4, 5.
      const auto request = livox::from_frame<livox::SetReturnModeRequest>(frame);
      const bool dual = config_.data_type >= 4;
      const bool ok = dual ? request.value == 2 : request.value <= 1;
      if (ok) return_mode_ = request.value;
      reply(return_code_ack(frame, ok ? 0 : 1));
    } else if (livox::frame_is<livox::GetReturnModeRequest>(frame)) {
      livox::from_frame<livox::GetReturnModeRequest>(frame);
      reply(livox::to_frame(livox::GetReturnModeAck{0, return_mode_}, frame.seq));
    } else if (livox::frame_is<livox::DeviceInfoRequest>(frame)) {
      livox::from_frame<livox::DeviceInfoRequest>(frame);
      reply(livox::to_frame(livox::DeviceInfoAck{0, config_.firmware_version}, frame.seq));
    } else if (livox::frame_is<livox::DisconnectRequest>(frame)) {
      livox::from_frame<livox::DisconnectRequest>(frame);
      reply(livox::to_frame(livox::DisconnectAck{0}, frame.seq));
      drop_host_locked();
    } else {
      reply(return_code_ack(frame, 1));
    }
  } catch (const livox::ProtocolError&) {
    // A known command with a body of the wrong size or value: refuse it as a device does.
    ++counters_.malformed_commands;
    reply(return_code_ack(frame, 1));
  }
}

void LivoxEmulator::send_loop() {
  // Wake-ups as precise as the kernel gives (the default 50 us timer slack would sit in every stamp).
  prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);
  const double cpu_at_start = thread_cpu_s();
  const int per_wake = config_.packets_per_wake;
  bool streaming = false;
  std::uint64_t next_packet = 0;                                // the next packet to make
  std::deque<std::pair<std::uint64_t, livox::Bytes>> prepared;  // made, not yet due
  std::uint64_t next_imu;
  {
    std::lock_guard lock(mutex_);
    next_imu = next_imu_index_;
  }
  const bool imu_source = maker_.has_imu_source() && model_has_imu_;
  const PacketLoss loss(config_.packet_loss_fraction, config_.packet_loss_seed);
  while (!stop_requested_) {
    const double t = now_true_s();
    bool sampling, imu_push;
    std::uint32_t status;
    sockaddr_in data_to{}, imu_to{};
    {
      std::lock_guard lock(mutex_);
      sampling = host_.has_value() && sampling_;
      imu_push = host_.has_value() && imu_push_;
      status = status_code_;
      data_to = host_data_address_;
      imu_to = host_imu_address_;
    }
    std::uint64_t sent_points = 0, sent_imu = 0, failures = 0, skipped = 0, lost = 0;
    double min_lateness_s = 1e9, max_lateness_s = -1e9;
    std::vector<livox::Bytes> recorded_points, recorded_imu;
    // IMU ticks run from power-on whether or not anybody listens (see EmulatedSources.hpp).
    while (imu_source && maker_.imu_time_s(next_imu) <= t) {
      livox::Bytes packet = maker_.imu_packet(next_imu, status);
      ++next_imu;
      if (!imu_push) continue;
      if (data_socket_.send_to(imu_to, packet)) {
        ++sent_imu;
        if (config_.record_sent) recorded_imu.push_back(std::move(packet));
      } else {
        ++failures;
      }
    }
    if (sampling) {
      if (!streaming) {
        next_packet = maker_.first_packet_at_or_after(t);
        prepared.clear();
        streaming = true;
      }
      const std::uint64_t oldest = prepared.empty() ? next_packet : prepared.front().first;
      if (t - maker_.packet_ready_time_s(oldest) > config_.max_send_lag_s) {
        const std::uint64_t resume = maker_.first_packet_at_or_after(t);
        skipped += resume - oldest;
        prepared.clear();
        next_packet = resume;
      }
      // Send what is due: made ahead while the thread waited, so a packet leaves as soon as its last shot
      // has fired instead of after the batch's encoding time.
      for (;;) {
        if (prepared.empty()) {
          if (maker_.packet_ready_time_s(next_packet) > t) break;
          prepared.emplace_back(next_packet, maker_.point_packet(next_packet, status));
          ++next_packet;
        }
        const double ready_s = maker_.packet_ready_time_s(prepared.front().first);
        if (ready_s > t) break;
        if (loss.lost(prepared.front().first)) {
          ++lost;
          prepared.pop_front();
          continue;
        }
        const bool sent = data_socket_.send_to(data_to, prepared.front().second);
        const double lateness_s = now_true_s() - ready_s;
        min_lateness_s = std::min(min_lateness_s, lateness_s);
        max_lateness_s = std::max(max_lateness_s, lateness_s);
        if (sent) {
          ++sent_points;
          if (config_.record_sent) recorded_points.push_back(std::move(prepared.front().second));
        } else {
          ++failures;
        }
        prepared.pop_front();
      }
      // The next batch, ready to go when the thread wakes at the last one's time.
      while (prepared.size() < static_cast<std::size_t>(per_wake)) {
        prepared.emplace_back(next_packet, maker_.point_packet(next_packet, status));
        ++next_packet;
      }
    } else {
      streaming = false;
      prepared.clear();
    }
    {
      std::lock_guard lock(mutex_);
      counters_.point_packets_sent += sent_points;
      counters_.packets_lost_simulated += lost;
      counters_.imu_packets_sent += sent_imu;
      counters_.send_failures += failures;
      counters_.packets_skipped_late += skipped;
      counters_.send_thread_cpu_s = thread_cpu_s() - cpu_at_start;
      if (sent_points > 0) {
        const bool first = counters_.point_packets_sent == sent_points;
        counters_.min_send_lateness_s = first ? min_lateness_s : std::min(counters_.min_send_lateness_s, min_lateness_s);
        counters_.max_send_lateness_s = first ? max_lateness_s : std::max(counters_.max_send_lateness_s, max_lateness_s);
      }
      next_imu_index_ = next_imu;
      for (auto& p : recorded_points) sent_points_.push_back(std::move(p));
      for (auto& p : recorded_imu) sent_imu_.push_back(std::move(p));
    }
    double wake_s = t + kMaxCommandWaitMs * 1e-3;
    if (sampling) wake_s = std::min(wake_s, maker_.packet_ready_time_s(prepared.back().first));
    if (imu_source) wake_s = std::min(wake_s, maker_.imu_time_s(next_imu));
    const auto wake_at =
        power_on_steady_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(wake_s));
    std::unique_lock lock(mutex_);
    wake_.wait_until(lock, wake_at, [this] { return stop_requested_.load(); });
  }
}

}  // namespace thermolio::sim
