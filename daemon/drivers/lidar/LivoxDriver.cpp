#include "daemon/drivers/lidar/LivoxDriver.hpp"

#include <poll.h>
#include <pthread.h>
#include <spdlog/spdlog.h>
#include <time.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <thread>

#include "common/livox/Commands.hpp"
#include "common/net/UdpSocket.hpp"
#include "common/timesync/ClockSync.hpp"
#include "daemon/drivers/lidar/LivoxModel.hpp"
#include "daemon/drivers/lidar/LivoxStatusText.hpp"
#include "daemon/drivers/lidar/TimestampGapCounter.hpp"

namespace thermolio::drivers {
namespace {

using net::ip_string;
using net::ipv4_address;
using net::ReceivedDatagram;
using net::UdpSocket;
using net::UdpSocketOptions;

constexpr int kMaxPollMs = 20;             // link checks and stop requests are seen this often
constexpr int kMaxDatagramsPerWake = 256;  // per socket, so one busy socket cannot starve the others
constexpr int kSyncFiguresEvery = 64;      // packets between copies of the ClockSync figures into Health
constexpr double kReadyPollS = 0.2;        // heartbeat period while waiting for the normal work state

std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
std::int64_t seconds_ns(double s) { return static_cast<std::int64_t>(std::llround(s * 1e9)); }

const LivoxDriverConfig& validated(const LivoxDriverConfig& config) {
  validate(config);
  return config;
}

SensorLinkStatus named_status(const char* name) {
  SensorLinkStatus s;
  s.name = name;
  return s;
}

std::string seconds_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}

}  // namespace

struct LivoxDriver::Impl {
  // Nested rather than in the file's anonymous namespace: in a unity build this file is compiled inside
  // another, and GCC (-Wsubobject-linkage) refuses members of a named class whose type has internal linkage.
  enum class Phase { kSearching, kHandshaking, kWaitingForNormal, kStartingSampling, kEnablingImu, kRunning };
  enum class Step { kHandshake, kStartSampling, kEnableImu };

  Impl(const LivoxDriverConfig& c, LidarCallbacks cb)
      : config(validated(c)),
        callbacks(std::move(cb)),
        // The point gap is set per packet (it depends on the data type); the IMU's is fixed by its rate.
        point_gaps(1.0, config.max_gap_s * 1e9),
        imu_gaps(1e9 / config.imu_rate_hz, config.max_gap_s * 1e9) {
    const auto host = ipv4_address(config.host_address, 0);
    std::memcpy(host_ip.data(), &host.sin_addr, 4);
  }

  // ---- configuration and sockets ----
  LivoxDriverConfig config;
  LidarCallbacks callbacks;
  std::array<std::uint8_t, 4> host_ip{};
  UdpSocket broadcast_socket, cmd_socket, data_socket, imu_socket;
  std::thread thread;
  std::atomic<bool> stop_requested{false};

  // ---- receive-thread state ----
  Phase phase = Phase::kSearching;
  sockaddr_in device_cmd{};
  in_addr device_ip{};
  std::string device_code;
  LivoxModel model;
  double interval_ns = 0;
  std::uint16_t next_seq = 1;
  struct Pending {
    Step step;
    livox::Bytes bytes;
    std::uint8_t cmd_set, cmd_id;
    std::uint16_t seq;
    std::int64_t deadline_ns;
    int attempts_left;
  };
  std::optional<Pending> pending;
  std::int64_t next_heartbeat_ns = 0;
  std::int64_t last_ack_ns = 0;
  std::int64_t running_since_ns = 0;
  std::int64_t last_point_ns = 0;  // steady; 0 = none this connection
  std::uint32_t last_status_code = 0;
  std::optional<timesync::ClockSync> sync;
  TimestampGapCounter point_gaps;
  TimestampGapCounter imu_gaps;
  livox::DataPacket packet;
  std::vector<std::byte> buffer = std::vector<std::byte>(65536);
  int packets_since_sync_copy = 0;

  // ---- shared with status() ----
  mutable std::mutex mutex;
  bool running = false;
  Phase shared_phase = Phase::kSearching;
  bool lost = false;  // a link loss not yet recovered from
  std::string reason = "not started";
  std::string abnormal;       // device status bits in words
  bool device_fatal = false;  // motor/system error, or work state error
  std::string imu_problem;    // IMU push refused
  bool imu_wanted = true;     // false once a model without IMU is found
  SensorLinkStatus lidar_status = named_status("lidar");
  SensorLinkStatus imu_status = named_status("imu");
  std::int64_t shared_last_point_ns = 0, shared_last_imu_ns = 0, shared_running_since_ns = 0;
  std::optional<LivoxDeviceIdentity> identity;
  LivoxDriverPorts ports;
  std::string socket_error;  // why the sockets could not be bound (retried), empty once bound

  // ---------------------------------------------------------------------------------------------------
  void set_reason(std::string text) {
    std::lock_guard lock(mutex);
    reason = std::move(text);
  }
  void publish_phase() {
    std::lock_guard lock(mutex);
    shared_phase = phase;
    shared_running_since_ns = running_since_ns;
  }
  void count_malformed(bool imu_socket_source) {
    std::lock_guard lock(mutex);
    ++(imu_socket_source ? imu_status : lidar_status).malformed;
  }

  void send_command(Step step, const livox::Frame& frame) {
    Pending p{step,
              livox::encode_frame(frame),
              frame.cmd_set,
              frame.cmd_id,
              frame.seq,
              steady_ns() + seconds_ns(config.ack_timeout_s),
              config.command_retries};
    cmd_socket.send_to(device_cmd, p.bytes);
    pending = std::move(p);
  }
  template <typename Message>
  void send_command(Step step, const Message& message) {
    send_command(step, livox::to_frame(message, next_seq++));
  }

  void start_searching(const std::string& why) {
    phase = Phase::kSearching;
    pending.reset();
    sync.reset();
    last_point_ns = 0;
    publish_phase();
    set_reason(why);
  }

  void link_lost(const std::string& why) {
    // Best effort: a device that still hears us stops streaming and broadcasts again, so it can be found.
    cmd_socket.send_to(device_cmd, livox::encode_message(livox::DisconnectRequest{}, next_seq++));
    {
      std::lock_guard lock(mutex);
      lost = true;
    }
    start_searching("link lost: " + why + "; searching again");
  }

  bool matches(const livox::BroadcastMessage& b, const std::string& ip) const {
    if (config.devices.empty() && config.broadcast_codes.empty() && config.device_addresses.empty())
      return true;
    for (const auto& d : config.devices) {
      if ((d.broadcast_code.empty() || d.broadcast_code == b.broadcast_code) &&
          (d.ip.empty() || d.ip == ip)) {
        return true;
      }
    }
    const auto listed = [](const std::vector<std::string>& list, const std::string& v) {
      return std::find(list.begin(), list.end(), v) != list.end();
    };
    return listed(config.broadcast_codes, b.broadcast_code) || listed(config.device_addresses, ip);
  }

  void on_broadcast(const ReceivedDatagram& d) {
    const livox::FrameResult decoded = livox::try_decode_frame(livox::ByteSpan(buffer.data(), d.size));
    if (!decoded.ok() || !livox::frame_is<livox::BroadcastMessage>(*decoded.frame)) {
      count_malformed(false);
      return;
    }
    livox::BroadcastMessage b;
    try {
      b = livox::from_frame<livox::BroadcastMessage>(*decoded.frame);
    } catch (const livox::ProtocolError&) {
      count_malformed(false);
      return;
    }
    if (phase != Phase::kSearching) return;
    const std::string ip = ip_string(d.from);
    if (!matches(b, ip)) return;
    const std::optional<LivoxModel> m = livox_model(b.device_type);
    if (!m) {
      set_reason("ignoring " + b.broadcast_code + " at " + ip + ": device type " +
                 std::to_string(b.device_type) + " is not a LiDAR this driver serves");
      return;
    }
    if (b.broadcast_code != device_code) {
      point_gaps.forget();  // another device: its stamps say nothing about the last one's losses
      imu_gaps.forget();
    }
    model = *m;
    device_code = b.broadcast_code;
    device_ip = d.from.sin_addr;
    device_cmd = d.from;
    if (config.device_command_port != 0) device_cmd.sin_port = htons(config.device_command_port);
    interval_ns = config.point_interval_ns > 0 ? config.point_interval_ns : model.point_interval_ns;
    {
      std::lock_guard lock(mutex);
      identity = LivoxDeviceIdentity{b.broadcast_code, ip, b.device_type, std::string(model.name)};
      imu_wanted = config.enable_imu && model.has_imu;
      imu_problem.clear();
      abnormal.clear();
      device_fatal = false;
    }
    phase = Phase::kHandshaking;
    publish_phase();
    set_reason("handshake with " + std::string(model.name) + " " + b.broadcast_code + " at " + ip + ":" +
               std::to_string(ntohs(device_cmd.sin_port)));
    livox::HandshakeRequest h;
    h.host_ip = host_ip;
    h.data_port = data_socket.port();
    h.cmd_port = cmd_socket.port();
    h.imu_port = config.separate_imu_port ? imu_socket.port() : data_socket.port();
    send_command(Step::kHandshake, h);
  }

  void start_sampling() {
    phase = Phase::kStartingSampling;
    publish_phase();
    send_command(Step::kStartSampling, livox::StartStopSamplingRequest{true});
  }

  // While waiting for the normal work state: sample once the device reports it; say what it reports
  // meanwhile (initialising with its progress, power-saving, standby).
  void on_work_state(const livox::HeartbeatAck& ack) {
    if (ack.work_state == 1) {
      start_sampling();
    } else if (ack.work_state == 0) {
      set_reason(std::string(model.name) + " " + device_code + " initialising (" + std::to_string(ack.ack_msg) +
                 " %), sampling once it reports normal");
    } else {
      set_reason(std::string(model.name) + " " + device_code + " reports work state " +
                 work_state_name(ack.work_state) + "; sampling once it reports normal");
    }
  }

  void enter_running() {
    phase = Phase::kRunning;
    running_since_ns = steady_ns();
    publish_phase();
    set_reason(std::string(model.name) + " " + device_code + " at " + ip_string(device_cmd) + ", sampling");
  }

  void on_pending_ack(const livox::Frame& frame) {
    const Step step = pending->step;
    pending.reset();
    const std::uint8_t code = frame.data.empty() ? 0xFF : static_cast<std::uint8_t>(frame.data[0]);
    switch (step) {
      case Step::kHandshake:
        if (code != 0) {
          start_searching("device " + device_code + " refused the handshake (return code " +
                          std::to_string(code) + "): another host may own it");
          return;
        }
        last_ack_ns = steady_ns();
        next_heartbeat_ns = last_ack_ns;  // at once: its ack tells whether the device is ready
        sync.emplace(config.clock_sync);
        if (config.heartbeat_period_s > 0) {
          // As the Livox SDK does: sample once a heartbeat ack reports the normal work state (a device
          // spinning up reports "initialising" and refuses to sample).
          phase = Phase::kWaitingForNormal;
          publish_phase();
          set_reason("connected to " + std::string(model.name) + " " + device_code + ", waiting for its normal "
                     "work state");
        } else {
          start_sampling();  // no heartbeats, nothing to wait on (tests of the device's own timeout)
        }
        return;
      case Step::kStartSampling:
        if (code != 0) {
          link_lost("device refused to start sampling (return code " + std::to_string(code) + ")");
          return;
        }
        if (config.enable_imu && model.has_imu) {
          phase = Phase::kEnablingImu;
          publish_phase();
          send_command(Step::kEnableImu, livox::SetImuPushFrequencyRequest{livox::kImuPush200Hz});
        } else {
          enter_running();
        }
        return;
      case Step::kEnableImu:
        if (code != 0) {
          std::lock_guard lock(mutex);
          imu_problem = "device refused the IMU push (return code " + std::to_string(code) + ")";
        }
        enter_running();
        return;
    }
  }

  void update_device_status(std::uint32_t status_code, std::optional<std::uint8_t> work_state) {
    const livox::LidarStatus s = livox::decode_lidar_status(status_code);
    std::string text = describe_abnormal(s);
    bool fatal = is_fatal(s);
    if (work_state && *work_state != 1) {
      // Not "normal": say which (power-saving, standby, error); only error stops the device working.
      fatal = fatal || *work_state == 4;
      text = std::string("work state ") + work_state_name(*work_state) + (text.empty() ? "" : "; " + text);
    }
    std::lock_guard lock(mutex);
    abnormal = std::move(text);
    device_fatal = fatal;
  }

  void on_command_socket(const ReceivedDatagram& d) {
    const livox::FrameResult decoded = livox::try_decode_frame(livox::ByteSpan(buffer.data(), d.size));
    if (!decoded.ok() || d.from.sin_addr.s_addr != device_ip.s_addr) {
      count_malformed(false);
      return;
    }
    const livox::Frame& frame = *decoded.frame;
    try {
      if (frame.packet_type == livox::PacketType::kAck && pending && frame.cmd_set == pending->cmd_set &&
          frame.cmd_id == pending->cmd_id && frame.seq == pending->seq) {
        on_pending_ack(frame);
      } else if (livox::frame_is<livox::HeartbeatAck>(frame)) {
        const auto ack = livox::from_frame<livox::HeartbeatAck>(frame);
        last_ack_ns = steady_ns();
        if (ack.work_state != 0) update_device_status(ack.ack_msg, ack.work_state);
        if (phase == Phase::kWaitingForNormal) on_work_state(ack);
      } else if (livox::frame_is<livox::AbnormalStatusPush>(frame)) {
        update_device_status(livox::from_frame<livox::AbnormalStatusPush>(frame).status_code, std::nullopt);
      }
      // Anything else (a late ack of a retried command, a message we do not use) is ignored.
    } catch (const livox::ProtocolError&) {
      count_malformed(false);
    }
  }

  bool accepting_data() const {
    return phase == Phase::kStartingSampling || phase == Phase::kEnablingImu || phase == Phase::kRunning;
  }

  void deliver_points(const ReceivedDatagram& d) {
    const livox::DataTypeLayout layout = *livox::layout_of(packet.header.data_type);
    const std::int64_t stamp = packet.timestamp_ns;
    point_gaps.set_expected_gap_ns(static_cast<double>(layout.firings) * interval_ns);
    const std::uint64_t missing = point_gaps.observe(stamp);
    // The device sends a packet once its last firing is measured: that instant pairs with the receive time.
    const auto span_ns =
        static_cast<std::int64_t>(std::llround(static_cast<double>(layout.firings - 1) * interval_ns));
    sync->add(stamp + span_ns, d.receive_realtime_ns);
    const std::optional<std::int64_t> mapped = sync->to_host(stamp);
    last_point_ns = steady_ns();
    if (packet.header.status_code != last_status_code) {
      last_status_code = packet.header.status_code;
      update_device_status(last_status_code, std::nullopt);
    }
    {
      std::lock_guard lock(mutex);
      ++lidar_status.received;
      lidar_status.dropped += missing;
      if (lost) {
        lost = false;
        ++lidar_status.reconnects;
      }
      shared_last_point_ns = last_point_ns;
      if (++packets_since_sync_copy >= kSyncFiguresEvery) {
        packets_since_sync_copy = 0;
        for (SensorLinkStatus* s : {&lidar_status, &imu_status}) {
          s->sync_offset_s = sync->offset_s();
          s->sync_drift_ppm = sync->drift_ppm();
          s->sync_residual_s = sync->residual_s();
        }
      }
    }
    if (!callbacks.on_points) return;
    LidarPacket out;
    set_stamps(out, d.receive_realtime_ns, stamp, mapped);
    out.sensor_model = model.name;
    out.bytes = std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(buffer.data()), d.size);
    out.parsed = &packet;
    callbacks.on_points(out);
  }

  void deliver_imu(const ReceivedDatagram& d) {
    const std::int64_t stamp = packet.timestamp_ns;
    const std::uint64_t missing = imu_gaps.observe(stamp);
    const std::optional<std::int64_t> mapped = sync->to_host(stamp);
    {
      std::lock_guard lock(mutex);
      ++imu_status.received;
      imu_status.dropped += missing;
      shared_last_imu_ns = steady_ns();
    }
    if (!callbacks.on_imu) return;
    ImuReading out;
    set_stamps(out, d.receive_realtime_ns, stamp, mapped);
    out.sample = *packet.imu;
    callbacks.on_imu(out);
  }

  void on_data_socket(const ReceivedDatagram& d, bool imu_port) {
    if (!accepting_data()) return;  // stale packets of a link given up, before the next handshake
    if (d.truncated || d.from.sin_addr.s_addr != device_ip.s_addr) {
      count_malformed(imu_port);
      return;
    }
    try {
      livox::parse_data_packet(livox::ByteSpan(buffer.data(), d.size), interval_ns, packet);
    } catch (const livox::ProtocolError&) {
      count_malformed(imu_port);
      return;
    }
    const bool is_imu = packet.imu.has_value();
    if (!is_imu && config.expected_data_type >= 0 && packet.header.data_type != config.expected_data_type) {
      count_malformed(imu_port);
      set_reason("device sends data type " + std::to_string(packet.header.data_type) + " (" +
                 std::string(livox::data_type_name(packet.header.data_type)) + "), the config expects " +
                 std::to_string(config.expected_data_type) + ": packets dropped");
      return;
    }
    try {
      if (is_imu) {
        deliver_imu(d);
      } else {
        deliver_points(d);
      }
    } catch (const std::exception& e) {
      set_reason(std::string("a consumer callback threw: ") + e.what());
    }
  }

  void check_timers() {
    const std::int64_t now = steady_ns();
    if (pending && now >= pending->deadline_ns) {
      if (pending->attempts_left > 0) {
        --pending->attempts_left;
        pending->deadline_ns = now + seconds_ns(config.ack_timeout_s);
        cmd_socket.send_to(device_cmd, pending->bytes);
      } else if (pending->step == Step::kHandshake) {
        start_searching("no handshake ack from " + device_code + " at " + ip_string(device_cmd) + " after " +
                        std::to_string(config.command_retries + 1) + " tries; searching");
      } else {
        link_lost("no ack to " +
                  std::string(pending->step == Step::kStartSampling ? "start sampling" : "IMU push") +
                  " after " + std::to_string(config.command_retries + 1) + " tries");
      }
    }
    const bool connected = phase == Phase::kWaitingForNormal || phase == Phase::kStartingSampling ||
                           phase == Phase::kEnablingImu || phase == Phase::kRunning;
    if (!connected) return;
    if (config.heartbeat_period_s > 0 && now >= next_heartbeat_ns) {
      cmd_socket.send_to(device_cmd, livox::encode_message(livox::HeartbeatRequest{}, next_seq++));
      // Waiting for the normal state: ask more often, so sampling starts soon after the device is ready.
      const double period_s = phase == Phase::kWaitingForNormal ? std::min(config.heartbeat_period_s, kReadyPollS)
                                                                 : config.heartbeat_period_s;
      next_heartbeat_ns = now + seconds_ns(period_s);
    }
    const std::int64_t limit = seconds_ns(config.reconnect_after_s);
    if (config.heartbeat_period_s > 0 && now - last_ack_ns > limit) {
      link_lost("no heartbeat ack for " + seconds_text(config.reconnect_after_s));
    } else if (phase == Phase::kRunning && now - std::max(last_point_ns, running_since_ns) > limit) {
      link_lost("no point data for " + seconds_text(config.reconnect_after_s));
    }
  }

  void drain(UdpSocket& socket, int which) {
    for (int i = 0; i < kMaxDatagramsPerWake; ++i) {
      const std::optional<ReceivedDatagram> d = socket.receive(buffer);
      if (!d) return;
      switch (which) {
        case 0:
          on_broadcast(*d);
          break;
        case 1:
          on_command_socket(*d);
          break;
        case 2:
          on_data_socket(*d, false);
          break;
        default:
          on_data_socket(*d, true);
          break;
      }
    }
  }

  // Binds the four sockets; on failure closes them all and keeps the reason for status().
  static constexpr double kBindRetryS = 2.0;
  bool open_sockets() {
    try {
      // Non-blocking: the driver's one thread polls all four and must never wait on a send.
      const UdpSocketOptions options{.non_blocking = true};
      // Only the broadcast port is shared: several hosts' drivers may listen to one device's broadcasts.
      broadcast_socket =
          UdpSocket(config.listen_address, config.broadcast_port, {.non_blocking = true, .share_port = true});
      cmd_socket = UdpSocket(config.host_address, config.cmd_port, options);
      data_socket = UdpSocket(config.host_address, config.data_port,
                              {.receive_buffer_bytes = config.receive_buffer_bytes, .non_blocking = true});
      if (config.separate_imu_port) imu_socket = UdpSocket(config.host_address, config.imu_port, options);
    } catch (const std::exception& e) {
      broadcast_socket = UdpSocket();
      cmd_socket = UdpSocket();
      data_socket = UdpSocket();
      imu_socket = UdpSocket();
      std::string why = e.what();
      if (why.find("ssign") != std::string::npos) {  // EADDRNOTAVAIL: "Cannot assign requested address"
        why += " (is " + config.host_address + " / " + config.listen_address +
               " an address of this machine? set sensors.lidar.host_address / listen_address)";
      }
      std::lock_guard lock(mutex);
      socket_error = std::move(why);
      return false;
    }
    std::lock_guard lock(mutex);
    socket_error.clear();
    ports = {broadcast_socket.port(), data_socket.port(), cmd_socket.port(),
             config.separate_imu_port ? imu_socket.port() : data_socket.port()};
    return true;
  }
  std::string bind_error() const {
    std::lock_guard lock(mutex);
    return socket_error;
  }

  void run() {
    while (!stop_requested && broadcast_socket.fd() < 0) {
      for (int i = 0; i < static_cast<int>(kBindRetryS * 10) && !stop_requested; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
      if (!stop_requested && open_sockets())
        spdlog::info("LivoxDriver: sockets bound on {}", config.host_address);
    }
    if (!stop_requested) loop();
  }

  void loop() {
    std::array<pollfd, 4> fds{{{broadcast_socket.fd(), POLLIN, 0},
                               {cmd_socket.fd(), POLLIN, 0},
                               {data_socket.fd(), POLLIN, 0},
                               {imu_socket.fd(), POLLIN, 0}}};
    std::array<UdpSocket*, 4> sockets{&broadcast_socket, &cmd_socket, &data_socket, &imu_socket};
    start_searching("listening for Livox broadcasts on " + config.listen_address + ":" +
                    std::to_string(broadcast_socket.port()));
    while (!stop_requested) {
      std::int64_t wait_ns = kMaxPollMs * 1'000'000LL;
      const std::int64_t now = steady_ns();
      if (pending) wait_ns = std::min(wait_ns, pending->deadline_ns - now);
      if (phase != Phase::kSearching && phase != Phase::kHandshaking && config.heartbeat_period_s > 0) {
        wait_ns = std::min(wait_ns, next_heartbeat_ns - now);
      }
      const int wait_ms = static_cast<int>(std::max<std::int64_t>(0, (wait_ns + 999'999) / 1'000'000));
      if (::poll(fds.data(), fds.size(), wait_ms) > 0) {
        // Commands first: an ack that starts sampling is handled before the data it unleashes.
        for (int which : {1, 0, 2, 3}) {
          if (fds[which].revents & POLLIN) drain(*sockets[which], which);
        }
      }
      check_timers();
    }
    if (phase != Phase::kSearching && phase != Phase::kHandshaking) {
      // Leave the device free for the next host instead of streaming into a closed port for 3 s.
      cmd_socket.send_to(device_cmd,
                         livox::encode_message(livox::StartStopSamplingRequest{false}, next_seq++));
      cmd_socket.send_to(device_cmd, livox::encode_message(livox::DisconnectRequest{}, next_seq++));
    }
  }

  std::vector<SensorLinkStatus> status() const {
    const std::int64_t now = steady_ns();
    std::lock_guard lock(mutex);
    SensorLinkStatus l = lidar_status;
    SensorLinkStatus i = imu_status;
    const std::int64_t stall = seconds_ns(config.stall_timeout_s);
    auto connected_state = [&](std::int64_t last_ns) {
      if (last_ns == 0 || last_ns < shared_running_since_ns) {
        return now - shared_running_since_ns > stall ? thermolio_msg_SENSOR_STALLED
                                                     : thermolio_msg_SENSOR_CONNECTED;
      }
      return now - last_ns > stall ? thermolio_msg_SENSOR_STALLED : thermolio_msg_SENSOR_STREAMING;
    };
    auto state_of = [&](std::int64_t last_ns) {
      if (!running) return thermolio_msg_SENSOR_NOT_CONFIGURED;
      switch (shared_phase) {
        case Phase::kSearching:
          return lost ? thermolio_msg_SENSOR_LOST : thermolio_msg_SENSOR_SEARCHING;
        case Phase::kHandshaking:
        case Phase::kWaitingForNormal:
        case Phase::kStartingSampling:
        case Phase::kEnablingImu:
          return thermolio_msg_SENSOR_CONNECTING;
        case Phase::kRunning:
          return connected_state(last_ns);
      }
      return thermolio_msg_SENSOR_ERROR;
    };
    l.state = device_fatal ? thermolio_msg_SENSOR_ERROR : state_of(shared_last_point_ns);
    l.detail = reason + (abnormal.empty() ? "" : "; device reports: " + abnormal);

    if (!config.enable_imu) {
      i.state = thermolio_msg_SENSOR_NOT_CONFIGURED;
      i.detail = "IMU disabled in the config (enable_imu: false)";
    } else if (!imu_wanted) {
      i.state = thermolio_msg_SENSOR_NOT_CONFIGURED;
      i.detail = (identity ? identity->model : std::string("this model")) + " has no IMU";
    } else if (!imu_problem.empty() && shared_phase == Phase::kRunning) {
      i.state = thermolio_msg_SENSOR_ERROR;
      i.detail = imu_problem;
    } else {
      i.state = device_fatal ? thermolio_msg_SENSOR_ERROR : state_of(shared_last_imu_ns);
      i.detail = l.detail;
      i.reconnects = l.reconnects;  // one link: the IMU comes back with it
    }
    if (running && !socket_error.empty()) {
      l.state = thermolio_msg_SENSOR_ERROR;
      l.detail = socket_error + "; retrying";
      if (config.enable_imu) {
        i.state = l.state;
        i.detail = l.detail;
      }
    }
    if (!config.report_imu_entry) return {l};  // another driver serves "imu" (sensors.imu.driver)
    return {l, i};
  }
};

LivoxDriver::LivoxDriver(const LivoxDriverConfig& config, LidarCallbacks callbacks)
    : impl_(std::make_unique<Impl>(config, std::move(callbacks))) {}

LivoxDriver::~LivoxDriver() { stop(); }

void LivoxDriver::start() {
  Impl& d = *impl_;
  if (d.thread.joinable()) return;
  {
    std::lock_guard lock(d.mutex);
    d.running = true;
    d.imu_wanted = d.config.enable_imu;
  }
  d.stop_requested = false;
  d.phase = Impl::Phase::kSearching;
  if (!d.open_sockets()) {
    // Not fatal: on a rig the daemon may start before the LiDAR's interface has its address (boot, cable
    // plugged in later). The lidar reports ERROR with the reason and the thread keeps trying.
    spdlog::warn("LivoxDriver: {}; retrying every {:.0f} s", d.bind_error(), Impl::kBindRetryS);
  }
  d.thread = std::thread([&d] { d.run(); });
}

void LivoxDriver::stop() {
  Impl& d = *impl_;
  if (!d.thread.joinable()) return;
  d.stop_requested = true;
  d.thread.join();
  d.broadcast_socket = UdpSocket();
  d.cmd_socket = UdpSocket();
  d.data_socket = UdpSocket();
  d.imu_socket = UdpSocket();
  std::lock_guard lock(d.mutex);
  d.running = false;
  d.reason = "stopped";
}

std::vector<SensorLinkStatus> LivoxDriver::status() const { return impl_->status(); }

LivoxDriverPorts LivoxDriver::ports() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->ports;
}

std::optional<LivoxDeviceIdentity> LivoxDriver::device() const {
  std::lock_guard lock(impl_->mutex);
  return impl_->identity;
}

double LivoxDriver::receive_thread_cpu_s() const {
  Impl& d = *impl_;
  if (!d.thread.joinable()) return 0.0;
  clockid_t clock{};
  if (pthread_getcpuclockid(d.thread.native_handle(), &clock) != 0) return 0.0;
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + ts.tv_nsec * 1e-9;
}

}  // namespace thermolio::drivers
