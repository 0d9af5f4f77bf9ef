# thermolio-daemon configuration (generated with `thermolio-daemon --print-default-config`).
# Rig name used as the DDS key of every sample; empty: host name [empty or 1..64 of A-Z a-z 0-9 _ . -]
device_id: ""
# DDS partition of the site this rig works on [1..64 of A-Z a-z 0-9 _ . -]
site: "default"
dds:
  # DDS domain id; -1: the domain of CYCLONEDDS_URI [-1 .. 232]
  domain_id: -1
  # Cyclone DDS XML profile (deploy/cyclonedds/*.xml); empty: CYCLONEDDS_URI
  profile: ""
health:
  # Period of the Health topic in seconds [0.1 .. 60.0] (settable at run time)
  period_s: 1.0
output:
  # Folder for saved trajectories, maps and reports [a non-empty path]
  directory: "out"
log:
  # Log level [one of: trace, debug, info, warn, error] (settable at run time)
  level: "info"
sensors:
  lidar:
    # LiDAR driver: livox (Livox SDK1 over UDP: Mid-40, Mid-70, Avia, Horizon) or none [one of: none, livox]
    driver: "none"
    # Livox broadcast codes (serials, 1..15 of A-Z a-z 0-9) to accept; with device_addresses: the first broadcasting device matching any entry is taken; both empty: the first device found
    broadcast_codes: []
    # IPv4 addresses of Livox devices to accept (see broadcast_codes)
    device_addresses: []
    # This host's address on the LiDAR's network, announced in the handshake; the data, command and IMU sockets are bound on it (127.0.0.1 with the simulator) [an IPv4 address (a.b.c.d)]
    host_address: "192.168.1.50"
    # Address the broadcast socket is bound on: 0.0.0.0 = every interface [an IPv4 address (a.b.c.d)]
    listen_address: "0.0.0.0"
    # UDP port where device broadcasts are received (Livox devices send to 55000); 0 = ephemeral [0 .. 65535]
    broadcast_port: 55000
    # UDP port for point data, told to the device in the handshake; 0 = ephemeral [0 .. 65535]
    data_port: 0
    # UDP port for command acks, told to the device in the handshake; 0 = ephemeral [0 .. 65535]
    cmd_port: 0
    # UDP port for IMU packets, told to the device in the handshake; 0 = ephemeral [0 .. 65535]
    imu_port: 0
    # UDP port the device takes commands on (65000 on SDK1 devices); 0 = the source port of its broadcasts [0 .. 65535]
    device_command_port: 65000
    # Seconds between heartbeats (a device drops a host after ~3 s without one) [0.1 .. 2.0]
    heartbeat_period_s: 1.0
    # Seconds to wait for a command's ack before sending it again [0.01 .. 5.0]
    ack_timeout_s: 0.5
    # Times an unacknowledged command is sent again before the device is given up [0 .. 20]
    command_retries: 3
    # Seconds without heartbeat ack or data after which the link is lost and the device searched for again; longer than heartbeat_period_s [0.5 .. 60.0]
    reconnect_after_s: 3.0
    # Seconds without point or IMU data while connected before the sensor is reported stalled; at most reconnect_after_s [0.05 .. 10.0]
    stall_timeout_s: 0.5
    # Livox point data type the pipeline expects; packets of another type are counted malformed; -1 = any [-1 .. 5]
    expected_data_type: -1
    # Ask the device to push its IMU (Avia, Horizon; the Mid-70 has none) [true or false]
    imu_enabled: true
    # Kernel receive buffer asked for the point-data socket, bytes (capped by net.core.rmem_max) [0 .. 268435456]
    receive_buffer_bytes: 4194304
    clock_sync:
      # Sliding window (device time, s) over which the LiDAR clock's offset and drift are fitted to the host clock; longer resolves drift better, shorter follows a changing drift sooner [1.0 .. 600.0]
      window_s: 30.0
      # Samples needed after a (re)connection before the LiDAR stamps are mapped onto the host clock (until then host stamps are receive times) [1 .. 100000]
      min_samples: 20
      # Once locked, a LiDAR sample this far (s) from the mapping is ignored as a delayed outlier [1e-04 .. 0.4]
      outlier_delay_s: 0.01
      # Largest drift (ppm) the LiDAR clock may have against the host clock; fits beyond it are bounded [0.0 .. 1000.0]
      max_drift_ppm: 500.0
      # Constant (s) added to every mapped LiDAR stamp, from calibration: the latency no receive-time statistic observes (transit, exposure to stamp) [-1.0 .. 1.0]
      fixed_offset_s: 0.0
  camera:
    # Thermal camera driver: aravis (GigE Vision through Aravis 0.8) or none [one of: none, aravis]
    driver: "none"
    # Open the camera with this GigE Vision serial number; empty: any (set at least one of serial_number, ip_address, device_id) [empty or 1..15 printable characters without spaces]
    serial_number: ""
    # Open the camera at this IPv4 address, directly, without broadcast discovery; empty: any [empty or an IPv4 address (a.b.c.d)]
    ip_address: ""
    # Open the camera with this Aravis device id (vendor-model-serial) or model name; empty: any [empty or 1..128 printable characters without spaces]
    device_id: ""
    # Pixel format to set (both arrive as 16-bit words; Mono14 in the low 14 bits); the camera must offer it [one of: Mono16, Mono14]
    pixel_format: "Mono16"
    # Acquisition frame rate in Hz [0.1 .. 1000.0]
    frame_rate_hz: 50.0
    # Image width in pixels; 0 (with height_px 0) keeps the camera's [0 .. 16384]
    width_px: 0
    # Image height in pixels; 0 (with width_px 0) keeps the camera's [0 .. 16384]
    height_px: 0
    # Frame buffers queued to the stream; a frame arriving while all are held is dropped [2 .. 1024]
    buffer_count: 16
    # GVSP packet size in bytes, 0 or at least 576 (0 keeps the camera's; jumbo 8000-9000 where the network allows) [0 .. 65000]
    packet_size_bytes: 0
    # Delay between GVSP packets the camera inserts, ns, to spread bursts on shared links; 0 keeps the camera's [0 .. 10000000]
    packet_delay_ns: 0
    # Seconds without a complete frame while streaming before the camera is reported stalled; longer than a frame period [0.05 .. 60.0]
    stall_timeout_s: 0.5
    # Seconds without a frame after which the camera is lost, closed and searched for again; at least stall_timeout_s [0.1 .. 600.0]
    lost_timeout_s: 3.0
    # Seconds between searches for the camera, and between attempts to configure one that refused [0.1 .. 60.0]
    reconnect_period_s: 1.0
    clock_sync:
      # Sliding window (device time, s) over which the camera clock's offset and drift are fitted to the host clock; longer resolves drift better, shorter follows a changing drift sooner [1.0 .. 600.0]
      window_s: 30.0
      # Samples needed after a (re)connection before the camera stamps are mapped onto the host clock (until then host stamps are receive times) [1 .. 100000]
      min_samples: 20
      # Once locked, a camera sample this far (s) from the mapping is ignored as a delayed outlier [1e-04 .. 0.4]
      outlier_delay_s: 0.01
      # Largest drift (ppm) the camera clock may have against the host clock; fits beyond it are bounded [0.0 .. 1000.0]
      max_drift_ppm: 500.0
      # Constant (s) added to every mapped camera stamp, from calibration: the latency no receive-time statistic observes (transit, exposure to stamp) [-1.0 .. 1.0]
      fixed_offset_s: 0.0
pipeline:
  # Start acquisition at launch instead of on `start` [true or false]
  start_on_launch: false
raw:
  # Publish the sensor streams on raw/lidar, raw/imu, raw/thermal (lossless) [true or false]
  publish: false
replay:
  # MCAP recording with raw topics to use as the sensor source instead of the drivers (--replay)
  file: ""
  # Replay only this device's streams; empty: all [empty or 1..64 of A-Z a-z 0-9 _ . -]
  device_id: ""
  # Replay speed: 1 = as recorded, 0 = as fast as possible [0.0 .. 1000.0]
  rate: 1.0
  # Shut down when the replay has been delivered [true or false]
  exit_when_done: false
