#include "daemon/DaemonConfig.hpp"

#include <arpa/inet.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "common/mapio/CloudWriter.hpp"
#include "common/util/Logging.hpp"
#include "daemon/calib/RecordedCamera.hpp"
#include "daemon/fusion/FusionStage.hpp"
#include "daemon/lio/LioPublisher.hpp"
#include "daemon/lio/LioStage.hpp"
#include "daemon/lio/RecordedLidarModel.hpp"

namespace thermolio::daemon {

bool is_valid_device_id(const std::string& id) {
  return !id.empty() && id.size() <= 64 && std::all_of(id.begin(), id.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
}

bool is_ipv4_address(const std::string& text) {
  in_addr address{};
  return text.find('\0') == std::string::npos && inet_pton(AF_INET, text.c_str(), &address) == 1;
}

bool is_livox_broadcast_code(const std::string& text) {
  // The broadcast carries the code in a 16-byte field, NUL-terminated: 15 characters at most.
  return !text.empty() && text.size() <= 15 &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return c < 0x80 && std::isalnum(c); });
}

namespace {

// Printable ASCII without spaces, 1..max_size characters (GigE Vision identification strings).
bool is_visible_ascii(const std::string& text, size_t max_size) {
  return !text.empty() && text.size() <= max_size &&
         std::all_of(text.begin(), text.end(), [](unsigned char c) { return c > 0x20 && c < 0x7f; });
}

bool empty_or_ipv4(const std::string& text) { return text.empty() || is_ipv4_address(text); }

// The ClockSync keys of one sensor, under PREFIX.clock_sync.
void add_clock_sync_keys(config::ConfigSchema& s, const std::string& prefix, ClockSyncSettings& c,
                         const std::string& sensor) {
  const std::string p = prefix + ".clock_sync.";
  s.add_double(p + "window_s", &c.window_s, 1.0, 600.0,
               "Sliding window (device time, s) over which the " + sensor +
                   " clock's offset and drift are fitted to the host clock; longer resolves drift better, shorter "
                   "follows a changing drift sooner");
  s.add_int(p + "min_samples", &c.min_samples, 1, 100000,
            "Samples needed after a (re)connection before the " + sensor +
                " stamps are mapped onto the host clock (until then host stamps are receive times)");
  // Kept below ClockSyncConfig::jump_threshold_s (0.5 s), which must not be smaller.
  s.add_double(p + "outlier_delay_s", &c.outlier_delay_s, 0.0001, 0.4,
               "Once locked, a " + sensor + " sample this far (s) from the mapping is ignored as a delayed outlier");
  s.add_double(p + "max_drift_ppm", &c.max_drift_ppm, 0.0, 1000.0,
               "Largest drift (ppm) the " + sensor + " clock may have against the host clock; fits beyond it are bounded");
  s.add_double(p + "fixed_offset_s", &c.fixed_offset_s, -1.0, 1.0,
               "Constant (s) added to every mapped " + sensor +
                   " stamp, from calibration: the latency no receive-time statistic observes (transit, exposure to stamp)");
}

}  // namespace

timesync::ClockSyncConfig ClockSyncSettings::clock_sync_config() const {
  timesync::ClockSyncConfig c;
  c.window_s = window_s;
  c.min_samples = min_samples;
  c.outlier_delay_s = outlier_delay_s;
  c.max_drift_ppm = max_drift_ppm;
  c.fixed_offset_s = fixed_offset_s;
  return c;
}

config::ConfigSchema DaemonConfig::schema() {
  config::ConfigSchema s;
  s.add_string_checked("device_id", &device_id, "Rig name used as the DDS key of every sample; empty: host name",
                       "empty or 1..64 of A-Z a-z 0-9 _ . -",
                       [](const std::string& v) { return v.empty() || is_valid_device_id(v); });
  s.add_string_checked("site", &site, "DDS partition of the site this rig works on", "1..64 of A-Z a-z 0-9 _ . -",
                       is_valid_device_id);
  s.add_int("dds.domain_id", &dds_domain_id, -1, 232, "DDS domain id; -1: the domain of CYCLONEDDS_URI");
  s.add_string("dds.profile", &dds_profile, "Cyclone DDS XML profile (deploy/cyclonedds/*.xml); empty: CYCLONEDDS_URI");
  s.add_double("health.period_s", &health_period_s, 0.1, 60.0, "Period of the Health topic in seconds", true);
  s.add_string_checked("output.directory", &output_directory, "Folder for saved trajectories, maps and reports",
                       "a non-empty path", [](const std::string& v) { return !v.empty(); });
  s.add_string("log.level", &log_level, "Log level", true, {"trace", "debug", "info", "warn", "error"});

  const char* ipv4 = "an IPv4 address (a.b.c.d)";
  const char* port = "UDP port";
  s.add_string("sensors.lidar.driver", &lidar.driver,
               "LiDAR driver: livox (Livox SDK1 over UDP: Mid-40, Mid-70, Avia, Horizon) or none", false,
               {"none", "livox"});
  s.add_string_list("sensors.lidar.broadcast_codes", &lidar.broadcast_codes,
                    "Livox broadcast codes (serials, 1..15 of A-Z a-z 0-9) to accept; with device_addresses: the "
                    "first broadcasting device matching any entry is taken; both empty: the first device found");
  s.add_string_list("sensors.lidar.device_addresses", &lidar.device_addresses,
                    "IPv4 addresses of Livox devices to accept (see broadcast_codes)");
  s.add_string_checked("sensors.lidar.host_address", &lidar.host_address,
                       "This host's address on the LiDAR's network, announced in the handshake; the data, command "
                       "and IMU sockets are bound on it (127.0.0.1 with the simulator)",
                       ipv4, is_ipv4_address);
  s.add_string_checked("sensors.lidar.listen_address", &lidar.listen_address,
                       "Address the broadcast socket is bound on: 0.0.0.0 = every interface", ipv4, is_ipv4_address);
  s.add_int("sensors.lidar.broadcast_port", &lidar.broadcast_port, 0, 65535,
            std::string(port) + " where device broadcasts are received (Livox devices send to 55000); 0 = ephemeral");
  s.add_int("sensors.lidar.data_port", &lidar.data_port, 0, 65535,
            std::string(port) + " for point data, told to the device in the handshake; 0 = ephemeral");
  s.add_int("sensors.lidar.cmd_port", &lidar.cmd_port, 0, 65535,
            std::string(port) + " for command acks, told to the device in the handshake; 0 = ephemeral");
  s.add_int("sensors.lidar.imu_port", &lidar.imu_port, 0, 65535,
            std::string(port) + " for IMU packets, told to the device in the handshake; 0 = ephemeral");
  s.add_int("sensors.lidar.device_command_port", &lidar.device_command_port, 0, 65535,
            std::string(port) + " the device takes commands on (65000 on SDK1 devices); 0 = the source port of "
                                "its broadcasts");
  s.add_double("sensors.lidar.heartbeat_period_s", &lidar.heartbeat_period_s, 0.1, 2.0,
               "Seconds between heartbeats (a device drops a host after ~3 s without one)");
  s.add_double("sensors.lidar.ack_timeout_s", &lidar.ack_timeout_s, 0.01, 5.0,
               "Seconds to wait for a command's ack before sending it again");
  s.add_int("sensors.lidar.command_retries", &lidar.command_retries, 0, 20,
            "Times an unacknowledged command is sent again before the device is given up");
  s.add_double("sensors.lidar.reconnect_after_s", &lidar.reconnect_after_s, 0.5, 60.0,
               "Seconds without heartbeat ack or data after which the link is lost and the device searched for "
               "again; longer than heartbeat_period_s");
  s.add_double("sensors.lidar.stall_timeout_s", &lidar.stall_timeout_s, 0.05, 10.0,
               "Seconds without point or IMU data while connected before the sensor is reported stalled; at most "
               "reconnect_after_s");
  s.add_int("sensors.lidar.expected_data_type", &lidar.expected_data_type, -1, 5,
            "Livox point data type the pipeline expects; packets of another type are counted malformed; -1 = any");
  s.add_bool("sensors.lidar.imu_enabled", &lidar.imu_enabled,
             "Ask the device to push its IMU (Avia, Horizon; the Mid-70 has none)");
  s.add_int("sensors.lidar.receive_buffer_bytes", &lidar.receive_buffer_bytes, 0, 256 << 20,
            "Kernel receive buffer asked for the point-data socket, bytes (capped by net.core.rmem_max)");
  add_clock_sync_keys(s, "sensors.lidar", lidar.clock_sync, "LiDAR");

  s.add_string("sensors.camera.driver", &camera.driver,
               "Thermal camera driver: aravis (GigE Vision through Aravis 0.8) or none", false, {"none", "aravis"});
  s.add_string_checked("sensors.camera.serial_number", &camera.serial_number,
                       "Open the camera with this GigE Vision serial number; empty: any (set at least one of "
                       "serial_number, ip_address, device_id)",
                       "empty or 1..15 printable characters without spaces",
                       [](const std::string& v) { return v.empty() || is_visible_ascii(v, 15); });
  s.add_string_checked("sensors.camera.ip_address", &camera.ip_address,
                       "Open the camera at this IPv4 address, directly, without broadcast discovery; empty: any",
                       "empty or an IPv4 address (a.b.c.d)", empty_or_ipv4);
  s.add_string_checked("sensors.camera.device_id", &camera.device_id,
                       "Open the camera with this Aravis device id (vendor-model-serial) or model name; empty: any",
                       "empty or 1..128 printable characters without spaces",
                       [](const std::string& v) { return v.empty() || is_visible_ascii(v, 128); });
  s.add_string("sensors.camera.pixel_format", &camera.pixel_format,
               "Pixel format to set (both arrive as 16-bit words; Mono14 in the low 14 bits); the camera must offer it",
               false, {"Mono16", "Mono14"});
  s.add_double("sensors.camera.frame_rate_hz", &camera.frame_rate_hz, 0.1, 1000.0, "Acquisition frame rate in Hz");
  s.add_int("sensors.camera.width_px", &camera.width_px, 0, 16384,
            "Image width in pixels; 0 (with height_px 0) keeps the camera's");
  s.add_int("sensors.camera.height_px", &camera.height_px, 0, 16384,
            "Image height in pixels; 0 (with width_px 0) keeps the camera's");
  s.add_int("sensors.camera.buffer_count", &camera.buffer_count, 2, 1024,
            "Frame buffers queued to the stream; a frame arriving while all are held is dropped");
  s.add_int("sensors.camera.packet_size_bytes", &camera.packet_size_bytes, 0, 65000,
            "GVSP packet size in bytes, 0 or at least 576 (0 keeps the camera's; jumbo 8000-9000 where the "
            "network allows)");
  s.add_int("sensors.camera.packet_delay_ns", &camera.packet_delay_ns, 0, 10'000'000,
            "Delay between GVSP packets the camera inserts, ns, to spread bursts on shared links; 0 keeps the camera's");
  s.add_double("sensors.camera.stall_timeout_s", &camera.stall_timeout_s, 0.05, 60.0,
               "Seconds without a complete frame while streaming before the camera is reported stalled; longer "
               "than a frame period");
  s.add_double("sensors.camera.lost_timeout_s", &camera.lost_timeout_s, 0.1, 600.0,
               "Seconds without a frame after which the camera is lost, closed and searched for again; at least "
               "stall_timeout_s");
  s.add_double("sensors.camera.reconnect_period_s", &camera.reconnect_period_s, 0.1, 60.0,
               "Seconds between searches for the camera, and between attempts to configure one that refused");
  add_clock_sync_keys(s, "sensors.camera", camera.clock_sync, "camera");

  s.add_bool("pipeline.start_on_launch", &start_on_launch, "Start acquisition at launch instead of on `start`");
  s.add_bool("raw.publish", &raw_publish, "Publish the sensor streams on raw/lidar, raw/imu, raw/thermal (lossless)");
  s.add_string("replay.file", &replay_file,
               "MCAP recording with raw topics to use as the sensor source instead of the drivers (--replay)");
  s.add_string_checked("replay.device_id", &replay_device_id, "Replay only this device's streams; empty: all",
                       "empty or 1..64 of A-Z a-z 0-9 _ . -",
                       [](const std::string& v) { return v.empty() || is_valid_device_id(v); });
  s.add_double("replay.rate", &replay_rate, 0.0, 1000.0, "Replay speed: 1 = as recorded, 0 = as fast as possible");
  s.add_bool("replay.exit_when_done", &replay_exit_when_done, "Shut down when the replay has been delivered");

  s.add_string("rig.file", &rig_file,
               "Rig calibration file (common/rig/README.md: extrinsics T_imu_lidar, camera, clock offsets); empty: "
               "the built-in default rig, the one thermolio-sim simulates");

  s.add_bool("lio.enabled", &lio.enabled,
             "Run the LiDAR-inertial odometry: publish pose and cloud, keep the trajectory");
  s.add_string("lio.preset", &lio.preset,
               "LiDAR whose estimator defaults the lio.* estimator keys start from (keys set in the file win); auto: "
               "the model of the replayed recording, else the rig file's lidar.model",
               false, {"auto", "mid70", "avia", "horizon"});
  s.add_double("lio.pose_rate_hz", &lio.pose_rate_hz, 1.0, 1000.0,
               "Rate of thermolio/pose (wall clock), from the IMU-propagated latest state; a pose is sent only when "
               "newer than the last");
  s.add_bool("lio.publish_cloud", &lio.publish_cloud,
             "Publish every processed scan on thermolio/cloud: deskewed world-frame points, Draco-encoded (with "
             "temperatures, by the fusion stage, when fusion.enabled)");
  s.add_int("lio.queue_capacity", &lio.queue_capacity, 16, 10'000'000,
            "Items (LiDAR packets + IMU samples) the queue in front of the estimator holds; when full the oldest is "
            "dropped (counted in Health as queue 'lio'); a replay waits once it is half full");
  s.add_double("lio.reset_after_gap_s", &lio.reset_after_gap_s, 0.0, 3600.0,
               "An IMU gap (or a host clock step back) longer than this, seconds, re-initialises the LIO; 0: never");
  s.add_string("lio.trajectory_file", &lio.trajectory_file,
               "Write the trajectory (TUM: t x y z qx qy qz qw, body = IMU frame, raw-topic stamps) here at exit; "
               "empty: only on `save` (--trajectory-out)");
  s.add_string("lio.stats_file", &lio.stats_file,
               "Write one CSV line per scan here (stamp_ns, processing_ms, iterations, residuals, status, stationary, "
               "map_points, rss_bytes); empty: none (--lio-stats-out)");
  add_lio_estimator_keys(s, lio.estimator, lio.estimator_ints);

  s.add_bool("fusion.enabled", &fusion.enabled,
             "Run the thermal fusion (needs lio.enabled): temperatures on thermolio/cloud, the thermal voxel map, "
             "thermolio/map_tile; without a camera the scans pass through unpainted");
  s.add_int("fusion.frame_queue_capacity", &fusion.frame_queue_capacity, 4, 100000,
            "Thermal frames queued in front of the fusion (and held waiting for their scans); when full the oldest "
            "is dropped (counted in Health as queue 'fusion/frames'); a replay waits once it is half full");
  s.add_int("fusion.scan_queue_capacity", &fusion.scan_queue_capacity, 2, 100000,
            "Scans queued between the LIO and the fusion; when full the oldest is dropped (queue 'fusion/scans')");
  s.add_double("fusion.camera_timeout_s", &fusion.camera_timeout_s, 0.01, 60.0,
               "A scan waits at most this long (s, wall time) for the thermal frames around it; with no frame for "
               "this long the camera counts as absent and scans go out unpainted at once");
  s.add_string("fusion.map_file", &fusion.map_file,
               "Write the thermal map here at exit (.ply, .pcd, .las or .csv by extension) and the map itself as "
               "MAP.tlmap beside it; empty: only on `save` (--map-out)");
  s.add_double("map.tile_rate_hz", &fusion.tile_rate_hz, 0.01, 100.0,
               "Rounds per second on thermolio/map_tile: each sends the changed map tiles, longest-waiting first, "
               "within map.tile_budget_kbit_s, Hz");
  s.add_double("map.tile_budget_kbit_s", &fusion.tile_budget_kbit_s, 10.0, 1e6,
               "Bandwidth of thermolio/map_tile, kbit/s of encoded tiles: changed tiles beyond it wait for the next "
               "rounds (unused budget carries over one round; a tile larger than a round still goes, paid from the "
               "next); at exit every pending tile is sent");
  s.add_bool("map.tile_statistics", &fusion.tile_statistics,
             "Live map tiles carry every voxel statistic (std, min, max, observations, first/last time: ~9.6 B per "
             "voxel); false: position and temperature only (~2.8 B). The saved map keeps them all");
  add_fusion_config_keys(s, fusion.config, fusion.ints);
  return s;
}

void DaemonConfig::validate(const std::string& source) const {
  const auto refuse = [&](const std::string& key, const std::string& why) {
    throw config::ConfigError(source, key, why);
  };
  const auto fmt = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };

  for (const std::string& code : lidar.broadcast_codes) {
    if (!is_livox_broadcast_code(code)) {
      refuse("sensors.lidar.broadcast_codes", "item '" + code + "' is not allowed; 1..15 of A-Z a-z 0-9");
    }
  }
  for (const std::string& address : lidar.device_addresses) {
    if (!is_ipv4_address(address)) {
      refuse("sensors.lidar.device_addresses", "item '" + address + "' is not an IPv4 address (a.b.c.d)");
    }
  }
  if (lidar.reconnect_after_s <= lidar.heartbeat_period_s) {
    refuse("sensors.lidar.reconnect_after_s", "value " + fmt(lidar.reconnect_after_s) +
                                                  " must be longer than sensors.lidar.heartbeat_period_s (" +
                                                  fmt(lidar.heartbeat_period_s) + ")");
  }
  if (lidar.stall_timeout_s > lidar.reconnect_after_s) {
    refuse("sensors.lidar.stall_timeout_s", "value " + fmt(lidar.stall_timeout_s) +
                                                " must not exceed sensors.lidar.reconnect_after_s (" +
                                                fmt(lidar.reconnect_after_s) + ")");
  }
  // The host's sockets must not share a port (0 = each gets its own ephemeral one).
  const std::pair<const char*, int64_t> ports[] = {{"sensors.lidar.broadcast_port", lidar.broadcast_port},
                                                   {"sensors.lidar.data_port", lidar.data_port},
                                                   {"sensors.lidar.cmd_port", lidar.cmd_port},
                                                   {"sensors.lidar.imu_port", lidar.imu_port}};
  for (size_t i = 0; i < std::size(ports); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (ports[i].second != 0 && ports[i].second == ports[j].second) {
        refuse(ports[i].first, "value " + std::to_string(ports[i].second) + " is already " + ports[j].first +
                                   "; each socket needs its own port (or 0)");
      }
    }
  }

  if (camera.driver == "aravis" && camera.serial_number.empty() && camera.ip_address.empty() &&
      camera.device_id.empty()) {
    refuse("sensors.camera.serial_number",
           "say which camera to open: set sensors.camera.serial_number, ip_address or device_id");
  }
  if ((camera.width_px == 0) != (camera.height_px == 0)) {
    refuse(camera.width_px == 0 ? "sensors.camera.width_px" : "sensors.camera.height_px",
           "width_px and height_px must both be 0 (keep the camera's) or both be set, got " +
               std::to_string(camera.width_px) + " x " + std::to_string(camera.height_px));
  }
  if (camera.packet_size_bytes != 0 && camera.packet_size_bytes < 576) {
    refuse("sensors.camera.packet_size_bytes",
           "value " + std::to_string(camera.packet_size_bytes) + " is out of range; allowed 0 or 576 .. 65000");
  }
  if (camera.stall_timeout_s * camera.frame_rate_hz <= 1.0) {
    refuse("sensors.camera.stall_timeout_s", "value " + fmt(camera.stall_timeout_s) +
                                                 " must be longer than a frame period at sensors.camera.frame_rate_hz " +
                                                 fmt(camera.frame_rate_hz));
  }
  if (camera.lost_timeout_s < camera.stall_timeout_s) {
    refuse("sensors.camera.lost_timeout_s", "value " + fmt(camera.lost_timeout_s) +
                                                " must be at least sensors.camera.stall_timeout_s (" +
                                                fmt(camera.stall_timeout_s) + ")");
  }

  // The estimator's own rules (ranges across keys); it names the key.
  try {
    lio.estimator_config().validate("lio");
  } catch (const std::invalid_argument& e) {
    // LioConfig names the key first ("lio.map.voxel_size_m = ..."): report it as the key.
    const std::string what = e.what();
    const std::size_t end = what.find_first_of(" :=");
    refuse(what.rfind("lio.", 0) == 0 && end != std::string::npos ? what.substr(0, end) : "lio", what);
  }

  if (!fusion.map_file.empty() && !mapio::is_cloud_extension_supported(fusion.map_file)) {
    refuse("fusion.map_file", "'" + fusion.map_file + "' must end in .ply, .pcd, .las or .csv");
  }
  // The fusion's rules across fields; FusionConfig names the field ("FusionConfig.max_range_m must be ...").
  try {
    fusion.fusion_config().validate();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::string prefix = "FusionConfig.";
    const std::size_t end = what.find(' ');
    refuse(what.rfind(prefix, 0) == 0 && end != std::string::npos ? "fusion." + what.substr(prefix.size(), end - prefix.size())
                                                                 : "fusion",
           what);
  }

  // The drivers' own rules, for the drivers in use: whatever the checks above missed is still named.
  try {
    if (lidar.driver == "livox") drivers::validate(livox_driver_config());
  } catch (const std::invalid_argument& e) {
    refuse("sensors.lidar", e.what());
  }
  try {
    if (camera.driver == "aravis") drivers::camera::validate(aravis_camera_config());
  } catch (const std::invalid_argument& e) {
    refuse("sensors.camera", e.what());
  }
}

dds::ParticipantConfig DaemonConfig::participant_config() const {
  dds::ParticipantConfig pc;
  if (dds_domain_id >= 0) pc.domain_id = static_cast<uint32_t>(dds_domain_id);
  pc.profile_path = dds_profile;
  pc.partitions = {site};
  return pc;
}

std::string DaemonConfig::resolved_device_id() const {
  if (!device_id.empty()) return device_id;
  char host[256] = {};
  if (gethostname(host, sizeof(host) - 1) != 0) return "thermolio";
  std::string id(host);
  std::replace_if(id.begin(), id.end(), [](unsigned char c) { return !(std::isalnum(c) || c == '-' || c == '_'); }, '-');
  return is_valid_device_id(id) ? id : "thermolio";
}

drivers::LivoxDriverConfig DaemonConfig::livox_driver_config() const {
  drivers::LivoxDriverConfig c;
  c.devices.clear();
  for (const std::string& code : lidar.broadcast_codes) c.devices.push_back({code, ""});
  for (const std::string& address : lidar.device_addresses) c.devices.push_back({"", address});
  c.host_address = lidar.host_address;
  c.listen_address = lidar.listen_address;
  c.broadcast_port = static_cast<std::uint16_t>(lidar.broadcast_port);
  c.data_port = static_cast<std::uint16_t>(lidar.data_port);
  c.cmd_port = static_cast<std::uint16_t>(lidar.cmd_port);
  c.imu_port = static_cast<std::uint16_t>(lidar.imu_port);
  c.device_command_port = static_cast<std::uint16_t>(lidar.device_command_port);
  c.heartbeat_period_s = lidar.heartbeat_period_s;
  c.ack_timeout_s = lidar.ack_timeout_s;
  c.command_retries = static_cast<int>(lidar.command_retries);
  c.reconnect_after_s = lidar.reconnect_after_s;
  c.stall_timeout_s = lidar.stall_timeout_s;
  if (lidar.expected_data_type >= 0) c.expected_data_type = static_cast<std::uint8_t>(lidar.expected_data_type);
  c.enable_imu = lidar.imu_enabled;
  c.receive_buffer_bytes = static_cast<int>(lidar.receive_buffer_bytes);
  c.clock_sync = lidar.clock_sync.clock_sync_config();
  return c;
}

drivers::camera::AravisCameraConfig DaemonConfig::aravis_camera_config() const {
  drivers::camera::AravisCameraConfig c;
  c.selector.serial_number = camera.serial_number;
  c.selector.ip_address = camera.ip_address;
  c.selector.device_id = camera.device_id;
  c.pixel_format = camera.pixel_format;
  c.frame_rate_hz = camera.frame_rate_hz;
  c.width_px = static_cast<uint32_t>(camera.width_px);
  c.height_px = static_cast<uint32_t>(camera.height_px);
  c.buffer_count = static_cast<int>(camera.buffer_count);
  c.packet_size_bytes = static_cast<uint32_t>(camera.packet_size_bytes);
  c.packet_delay_ns = camera.packet_delay_ns;
  c.stall_timeout_s = camera.stall_timeout_s;
  c.lost_timeout_s = camera.lost_timeout_s;
  c.reconnect_period_s = camera.reconnect_period_s;
  c.clock_sync = camera.clock_sync.clock_sync_config();
  return c;
}

rig::RigCalibration DaemonConfig::load_rig() const {
  if (rig_file.empty()) {
    // No built-in rig: a camera's intrinsics, radiometry and T_cam_lidar are the rig's own, from its file. A
    // LiDAR alone runs on the Avia's factory IMU offset (rig::lidar_only_rig).
    const bool replaying = !replay_file.empty();
    const bool camera_in_use =
        replaying ? recording_has_thermal(replay_file, replay_device_id) : camera.driver != "none";
    if (camera_in_use) {
      throw config::ConfigError(
          "daemon config", "rig.file",
          std::string(replaying ? "the replayed recording " + replay_file + " has thermal frames"
                                : "the camera is on (sensors.camera.driver " + camera.driver + ")") +
              " but no rig file is set: the camera's intrinsics, radiometry and T_cam_lidar come from it. "
              "Set rig.file "
              "or give --rig RIG.yaml: the rig's calibration (thermolio-calib writes one), for the simulator "
              "deploy/config/sim-rig.yaml or the rig.yaml of its truth folder");
    }
    return rig::lidar_only_rig();
  }
  try {
    return rig::RigCalibration::load_file(rig_file);
  } catch (const config::ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw config::ConfigError(rig_file, "rig.file", e.what());
  }
}

std::string DaemonConfig::lio_preset_model() const {
  if (lio.preset != "auto") return lio.preset;
  if (!replay_file.empty()) {
    if (auto model = recorded_lidar_model(replay_file, replay_device_id)) return *model;
  }
  return load_rig().lidar.model;
}

void DaemonConfig::apply_lio_preset(const std::string& model) {
  lio.estimator = lio::lio_defaults_for(model);
  lio.estimator_ints = LioIntegerKeys::of(lio.estimator);
  lio.defaults_model = model;
}

void load_with_lio_preset(DaemonConfig& config, const std::function<void()>& load, const std::string& source) {
  load();
  const std::string model = config.lio_preset_model();
  if (model == config.lio.defaults_model) return;
  try {
    config.apply_lio_preset(model);
  } catch (const std::invalid_argument& e) {
    throw config::ConfigError(source, "lio.preset",
                              "no LIO defaults for LiDAR model '" + model + "' (" + e.what() +
                                  "); set lio.preset to mid70, avia or horizon");
  }
  load();
}

LioStageConfig DaemonConfig::lio_stage_config(const rig::RigCalibration& rig) const {
  LioStageConfig c;
  c.lio = lio.estimator_config();
  c.lidar_model = lio.defaults_model;
  c.T_imu_lidar = rig.T_imu_lidar;
  c.queue_capacity = static_cast<std::size_t>(lio.queue_capacity);
  c.reset_after_gap_s = lio.reset_after_gap_s;
  c.stats_file = lio.stats_file;
  return c;
}

LioPublisherConfig DaemonConfig::lio_publisher_config() const {
  LioPublisherConfig c;
  c.pose_rate_hz = lio.pose_rate_hz;
  c.publish_cloud = lio.publish_cloud && !fusion_active();
  return c;
}

FusionStageConfig DaemonConfig::fusion_stage_config(const rig::RigCalibration& rig, const std::string& session_id) const {
  FusionStageConfig c;
  c.fusion = fusion.fusion_config();
  c.intrinsics = rig.camera.intrinsics;
  c.radiometry = rig.camera.radiometry;
  // Body = IMU: p_cam = T_cam_lidar * p_lidar = T_cam_lidar * T_imu_lidar^-1 * p_body.
  c.T_cam_body = rig.T_cam_lidar * rig.T_imu_lidar.inverse();
  c.frame_queue_capacity = static_cast<std::size_t>(fusion.frame_queue_capacity);
  c.scan_queue_capacity = static_cast<std::size_t>(fusion.scan_queue_capacity);
  c.camera_timeout_s = fusion.camera_timeout_s;
  c.session_id = session_id;
  c.calibration_revision = rig.calibration.revision;
  return c;
}

}  // namespace thermolio::daemon
