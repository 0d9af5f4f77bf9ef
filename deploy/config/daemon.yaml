# thermolio-daemon configuration (generated with `thermolio-daemon --print-default-config`).
anomaly:
  # Detect thermal anomalies on the map as it grows and publish them on thermolio/anomaly (needs fusion.enabled) [true or false]
  enabled: true
  # Examine the tiles changed since the last examination every this long, s (and the whole map once more at exit) [0.1 .. 3600.0]
  interval_s: 3.0
  # Niceness of the examination's thread: the LIO and the fusion come first [0 .. 19]
  thread_nice: 10
  # Surface cells: up to two planes are fitted in each cube of this edge, m [0.05 .. 5.0]
  cell_size_m: 0.25
  # A voxel lies on a cell's plane within this distance, m [0.001 .. 1.0]
  plane_tolerance_m: 0.03
  # Fewest voxels of a cell's plane (fewer: clutter, not examined) [3 .. 100000]
  min_plane_voxels: 12
  # Voxels this close to another surface (a corner, a step) are edges and are not examined, m [0.0 .. 1.0]
  edge_margin_m: 0.06
  # Background of a voxel: its surface's cells within this radius, m (wider than the largest anomaly, so that the surface's own temperature stays the most common one) [0.1 .. 20.0]
  background_radius_m: 2.0
  # Background: the most common temperature of the surface, within +-this (or twice the local scatter), degC [0.01 .. 10.0]
  background_window_c: 0.2
  # Cells whose planes differ by less than this belong to one surface, deg [0.1 .. 90.0]
  same_surface_angle_deg: 15.0
  # ... and whose centres lie this close to each other's plane, m [0.001 .. 1.0]
  same_surface_offset_m: 0.05
  # Voxels whose observations' mean quality weight (the fusion's incidence, range, border and blur factors) is below this are not examined [0.0 .. 1.0]
  min_observation_weight: 0.1
  # The camera's NETD, degC [0.0 .. 5.0]
  camera_netd_c: 0.05
  # A voxel is anomalous beyond this many standard deviations of its surface's local scatter (and its own noise) [1.0 .. 50.0]
  detection_sigma: 4.0
  # ... and at least this far from its background, degC [0.0 .. 50.0]
  min_detection_delta_c: 0.25
  # A cluster extends to where |dT| falls below this fraction of its peak [0.05 .. 0.95]
  extent_fraction: 0.5
  # Clusters whose peak |dT| is below this are not reported, degC [0.0 .. 50.0]
  min_report_delta_c: 0.4
  # Clusters smaller than this are not reported (cracks: see min_crack_length_m), m^2 [0.0 .. 1000.0]
  min_report_area_m2: 0.05
  # Clusters whose mean |dT| exceeds this are set aside (a sun/shade boundary, a heat source), degC [0.1 .. 200.0]
  max_defect_delta_c: 8.0
  # A cluster at most this wide ... [0.001 .. 1.0]
  crack_max_width_m: 0.12
  # ... and this many times longer than wide is a crack [1.0 .. 1000.0]
  crack_min_aspect: 4.0
  # Cracks shorter than this are not reported, m [0.0 .. 100.0]
  min_crack_length_m: 0.3
  # A warm cluster this elongated (wider than a crack) is a thermal bridge; a compact warm one a delamination [1.0 .. 1000.0]
  bridge_min_aspect: 3.0
  # Clusters (not cracks) whose contrast rises from 25 % to 75 % of its peak within this distance are set aside: reflections (glass) and shadows, m [0.0 .. 10.0]
  reflection_max_edge_width_m: 0.04
  # Sharp-edged clusters at least this large are reflections and leave every background, m^2 [0.0 .. 1000.0]
  reflection_min_area_m2: 0.5
  # Clusters mostly within this distance of a reflection (a window's frame, its blurred edge) are not reported, m (0: off) [0.0 .. 2.0]
  reflection_margin_m: 0.15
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
    # Livox broadcast codes (serials) to accept; with device_addresses: the first broadcasting device matching any entry is taken; both empty: the first device found [every item 1..15 of A-Z a-z 0-9]
    broadcast_codes: []
    # IPv4 addresses of Livox devices to accept (see broadcast_codes) [every item an IPv4 address (a.b.c.d)]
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
    # IMU packets to a socket of their own (imu_port) instead of the data port, which is what the Livox SDK asks a device for [true or false]
    separate_imu_port: false
    # UDP port for IMU packets with separate_imu_port, told to the device in the handshake; 0 = ephemeral [0 .. 65535]
    imu_port: 0
    # UDP port the device takes commands on (65000 on SDK1 devices); 0 = the source port of its broadcasts [0 .. 65535]
    device_command_port: 65000
    # Seconds between heartbeats (a device drops a host after ~3 s without one); 0: never (tests of the device's timeout) [0.0 or 0.1 .. 2.0]
    heartbeat_period_s: 1.0
    # Seconds to wait for a command's ack before sending it again [> 0.0 and <= 5.0]
    ack_timeout_s: 0.5
    # Times an unacknowledged command is sent again before the device is given up [0 .. 20]
    command_retries: 3
    # Seconds without heartbeat ack or data after which the link is lost and the device searched for again; longer than heartbeat_period_s [> 0.0 and <= 60.0]
    reconnect_after_s: 3.0
    # Seconds without point or IMU data while connected before the sensor is reported stalled; at most reconnect_after_s [> 0.0 and <= 10.0]
    stall_timeout_s: 0.5
    # Livox point data type the pipeline expects; packets of another type are counted malformed; -1 = any [-1 .. 5]
    expected_data_type: -1
    # Ask the device to push its IMU (Avia, Horizon; the Mid-70 has none) [true or false]
    imu_enabled: true
    # Time between firings, ns; 0 = the model's (Mid-70 10 us, Avia/Horizon 4.167 us) [0.0 .. 1e+09]
    point_interval_ns: 0.0
    # The device's IMU push rate, Hz: the expected gap between IMU stamps [> 0.0]
    imu_rate_hz: 200.0
    # A jump of the device stamps larger than this (s, or backwards) is a discontinuity (reboot, clock set), not lost packets [> 0.0]
    max_gap_s: 60.0
    clock_sync:
      # Sliding window (device time, s) over which the device clock's offset and drift are fitted to the host clock; longer resolves drift better, shorter follows a changing drift sooner [1.0 .. 600.0]
      window_s: 30.0
      # Sub-window (s) of which only the lowest-delay sample is kept; at most window_s, and at most 100000 of them in a window [> 0.0]
      bucket_s: 0.25
      # Samples needed after a (re)connection before the device stamps are mapped onto the host clock (until then host stamps are receive times) [1 .. 100000]
      min_samples: 20
      # Largest drift (ppm) the device clock may have against the host clock; fits beyond it are bounded [0.0 .. 1000.0]
      max_drift_ppm: 500.0
      # A sample this far (s) from the mapping is a clock jump candidate (device reboot, clock set); above outlier_delay_s [> 0.0]
      jump_threshold_s: 0.5
      # Consecutive consistent jump candidates that declare a jump (fewer are outliers) [1 .. 100000]
      jump_confirm_samples: 5
      # Once locked, a sample this far (s) from the mapping is ignored as a delayed outlier; below jump_threshold_s [> 0.0]
      outlier_delay_s: 0.01
      # Every sample rejected for this long (s, host time): the mapping is acquired again, as after a jump [> 0.0]
      reacquire_after_s: 2.0
      # Constant (s) added to every mapped stamp, from calibration: the latency no receive-time statistic observes (transit, exposure to stamp) [-1.0 .. 1.0]
      fixed_offset_s: 0.0
    # Kernel receive buffer asked for the point-data socket, bytes (capped by net.core.rmem_max) [0 .. 268435456]
    receive_buffer_bytes: 4194304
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
    # Acquisition frame rate in Hz [> 0.0 and <= 1000.0]
    frame_rate_hz: 50.0
    # Image width in pixels; 0 (with height_px 0) keeps the camera's [0 .. 16384]
    width_px: 0
    # Image height in pixels; 0 (with width_px 0) keeps the camera's [0 .. 16384]
    height_px: 0
    # Frame buffers queued to the stream; a frame arriving while all are held is dropped [2 .. 1024]
    buffer_count: 16
    # GVSP packet size in bytes (0 keeps the camera's; jumbo 8000-9000 where the network allows) [0 or 576 .. 65000]
    packet_size_bytes: 0
    # Delay between GVSP packets the camera inserts, ns, to spread bursts on shared links; 0 keeps the camera's [0 .. 10000000]
    packet_delay_ns: 0
    # Seconds without a complete frame while streaming before the camera is reported stalled; longer than a frame period [> 0.0 and <= 60.0]
    stall_timeout_s: 0.5
    # Seconds without a frame after which the camera is lost, closed and searched for again; at least stall_timeout_s [> 0.0 and <= 600.0]
    lost_timeout_s: 3.0
    # Seconds between searches for the camera, and between attempts to configure one that refused [> 0.0 and <= 60.0]
    reconnect_period_s: 1.0
    clock_sync:
      # Sliding window (device time, s) over which the device clock's offset and drift are fitted to the host clock; longer resolves drift better, shorter follows a changing drift sooner [1.0 .. 600.0]
      window_s: 30.0
      # Sub-window (s) of which only the lowest-delay sample is kept; at most window_s, and at most 100000 of them in a window [> 0.0]
      bucket_s: 0.25
      # Samples needed after a (re)connection before the device stamps are mapped onto the host clock (until then host stamps are receive times) [1 .. 100000]
      min_samples: 20
      # Largest drift (ppm) the device clock may have against the host clock; fits beyond it are bounded [0.0 .. 1000.0]
      max_drift_ppm: 500.0
      # A sample this far (s) from the mapping is a clock jump candidate (device reboot, clock set); above outlier_delay_s [> 0.0]
      jump_threshold_s: 0.5
      # Consecutive consistent jump candidates that declare a jump (fewer are outliers) [1 .. 100000]
      jump_confirm_samples: 5
      # Once locked, a sample this far (s) from the mapping is ignored as a delayed outlier; below jump_threshold_s [> 0.0]
      outlier_delay_s: 0.01
      # Every sample rejected for this long (s, host time): the mapping is acquired again, as after a jump [> 0.0]
      reacquire_after_s: 2.0
      # Constant (s) added to every mapped stamp, from calibration: the latency no receive-time statistic observes (transit, exposure to stamp) [-1.0 .. 1.0]
      fixed_offset_s: 0.0
  imu:
    # IMU: lidar (the LiDAR's built-in one: Avia, Horizon), mavlink (a flight controller's over MAVLink UDP, an external IMU: rig.yaml's T_imu_lidar says where it sits) or none [one of: lidar, mavlink, none]
    driver: "lidar"
    # Address the MAVLink socket is bound on (0.0.0.0: every interface) [an IPv4 address (a.b.c.d)]
    listen_address: "0.0.0.0"
    # UDP port the flight controller streams to (PX4's onboard link: 14540); 0 = ephemeral [0 .. 65535]
    listen_port: 14540
    # MAVLink system id of the vehicle to read (0: the first one heard)
    system_id: 0
    # IMU message to read: auto (HIGHRES_IMU if it comes, else SCALED_IMU), highres_imu, scaled_imu [one of: auto, highres_imu, scaled_imu]
    imu_message: "auto"
    # The stream's IMU rate, Hz: the expected gap between stamps (losses are counted from it) [> 0.0]
    imu_rate_hz: 200.0
    # Seconds between TIMESYNC requests to the flight controller; 0: never [0.0 .. 60.0]
    timesync_period_s: 1.0
    # This computer's MAVLink system id (the vehicle's, as a companion)
    own_system_id: 1
    # This computer's MAVLink component id (191: MAV_COMP_ID_ONBOARD_COMPUTER)
    own_component_id: 191
    # Seconds without an IMU message before the IMU is reported stalled [> 0.0]
    stall_timeout_s: 0.5
    # Seconds without any message before the flight controller is reported lost [> 0.0]
    lost_after_s: 3.0
    # A jump of the FC's stamps larger than this (or backwards) is a reboot, not lost samples [> 0.0]
    max_gap_s: 60.0
    clock_sync:
      # Sliding window (device time, s) over which the device clock's offset and drift are fitted to the host clock; longer resolves drift better, shorter follows a changing drift sooner [1.0 .. 600.0]
      window_s: 30.0
      # Sub-window (s) of which only the lowest-delay sample is kept; at most window_s, and at most 100000 of them in a window [> 0.0]
      bucket_s: 0.25
      # Samples needed after a (re)connection before the device stamps are mapped onto the host clock (until then host stamps are receive times) [1 .. 100000]
      min_samples: 20
      # Largest drift (ppm) the device clock may have against the host clock; fits beyond it are bounded [0.0 .. 1000.0]
      max_drift_ppm: 500.0
      # A sample this far (s) from the mapping is a clock jump candidate (device reboot, clock set); above outlier_delay_s [> 0.0]
      jump_threshold_s: 0.5
      # Consecutive consistent jump candidates that declare a jump (fewer are outliers) [1 .. 100000]
      jump_confirm_samples: 5
      # Once locked, a sample this far (s) from the mapping is ignored as a delayed outlier; below jump_threshold_s [> 0.0]
      outlier_delay_s: 0.01
      # Every sample rejected for this long (s, host time): the mapping is acquired again, as after a jump [> 0.0]
      reacquire_after_s: 2.0
      # Constant (s) added to every mapped stamp, from calibration: the latency no receive-time statistic observes (transit, exposure to stamp) [-1.0 .. 1.0]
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
  # Shut down when the replay has been delivered (batch reprocessing) [true or false]
  exit_when_done: false
session:
  # The site's offset from UTC in hours (e.g. 8 for China Standard Time): a saved session's session.json gives its local time of day, which the analysis of epochs across the day reads [-14.0 .. 14.0]
  utc_offset_h: 0.0
  # Save the session into this folder at exit, as the `save` command does (--save-out); empty: not
  save_at_exit: ""
rig:
  # Rig calibration file (common/rig/README.md: extrinsics T_imu_lidar, camera, clock offsets); needed when a camera runs (the simulator's: deploy/config/sim-rig.yaml); empty with a LiDAR alone: the Avia's factory IMU offset
  file: ""
lio:
  # Run the LiDAR-inertial odometry: publish pose and cloud, keep the trajectory [true or false]
  enabled: true
  # LiDAR whose estimator defaults the lio.* estimator keys start from (keys set in the file win); auto: the model of the replayed recording, else the rig file's lidar.model [one of: auto, mid70, avia, horizon]
  preset: "auto"
  # Rate of thermolio/pose (wall clock), from the IMU-propagated latest state; a pose is sent only when newer than the last [1.0 .. 1000.0]
  pose_rate_hz: 50.0
  # Publish every processed scan on thermolio/cloud: deskewed world-frame points, Draco-encoded (with temperatures, by the fusion stage, when fusion.enabled) [true or false]
  publish_cloud: true
  # Write the trajectory (TUM: t x y z qx qy qz qw, body = IMU frame, raw-topic stamps) here at exit; empty: only on `save` (--trajectory-out)
  trajectory_file: ""
  # Items (LiDAR packets + IMU samples) the queue in front of the estimator holds; when full the oldest is dropped (counted in Health as queue 'lio'); a replay waits once it is half full [16 .. 10000000]
  queue_capacity: 20000
  # Write one CSV line per scan here (stamp_ns, processing_ms, iterations, residuals, status, stationary, map_points, rss_bytes); empty: none (--lio-stats-out)
  stats_file: ""
  # An IMU gap (or a host clock step back) longer than this, seconds, re-initialises the LIO; 0: never [0.0 .. 3600.0]
  reset_after_gap_s: 0.5
  scan:
    # LiDAR scan period, seconds: packets are cut into scans at multiples of it on the host clock (0.1: 10 Hz scans) [0.001 .. 10.0]
    scan_period_s: 0.1
    # Returns closer than this, metres, are dropped (the rig itself, the operator) [0.0 .. 1000.0]
    min_range_m: 0.5
    # Returns farther than this, metres, are dropped; above lio.scan.min_range_m [> 0.0 and <= 10000.0]
    max_range_m: 200.0
    # Dual-return data types: keep only the first (strongest) return [true or false]
    first_return_only: false
    # A packet this much (s) before the last scan handed out is a host clock step back: the assembler starts over; at least lio.scan.scan_period_s [0.001 .. 3600.0]
    backward_jump_reset_s: 1.0
  map:
    # Cell size of the voxel-hash map, metres [0.01 .. 100.0]
    voxel_size_m: 0.5
    # Map points a voxel holds at most (bounded density; each voxel reserves 12 B per point) [1 .. 256]
    max_points_per_voxel: 20
    # A new point closer than this (m) to one already in its voxel is not added; at most voxel_size_m [0.0 .. 100.0]
    min_point_spacing_m: 0.1
    # Voxels farther than this (m) from the rig are dropped: the local map follows the rig (memory bound) [> 0.0 and <= 1e+06]
    window_radius_m: 100.0
    # Voxels searched for nearest neighbours: 1 (own), 7 (faces), 19 (edges) or 27 (all) [1, 7, 19 or 27]
    search_neighbourhood: 7
    # The map window is swept once the rig moved this far (m) since the last sweep; 0: every scan [0.0 .. 1e+06]
    recentre_min_travel_m: 1.0
  # Voxel-grid leaf (m) the scan is downsampled with before the update; 0: no downsampling [0.0 .. 100.0]
  downsample_leaf_m: 0.5
  # A scan with fewer downsampled points is not used for an update [3 .. 1000000]
  min_points_per_scan: 50
  # Voxel-grid leaf (m) the scan is filtered with before it is inserted into the map (finer than lio.downsample_leaf_m); 0: every point [>= 0.0]
  map_insert_leaf_m: 0.2
  # Gyroscope white noise density, rad/s/sqrt(Hz) [> 0.0]
  gyro_noise_density_rad_s_sqrt_hz: 0.0012
  # Accelerometer white noise density, m/s^2/sqrt(Hz) [> 0.0]
  acc_noise_density_m_s2_sqrt_hz: 0.01
  # Gyroscope bias random walk, rad/s^2/sqrt(Hz) [> 0.0]
  gyro_bias_walk_rad_s2_sqrt_hz: 1e-04
  # Accelerometer bias random walk, m/s^3/sqrt(Hz) [> 0.0]
  acc_bias_walk_m_s3_sqrt_hz: 0.001
  # A longer gap between IMU samples (s) is counted and reported; propagation bridges it [> 0.0 and <= 3600.0]
  imu_max_gap_s: 0.1
  # What predicts the motion between scans: imu (LiDAR-inertial), constant_velocity (LiDAR-only, no IMU), auto (the IMU when samples arrive, constant velocity when none did within lio.no_imu_after_s) [one of: auto, imu, constant_velocity]
  motion_model: auto
  # lio.motion_model auto: LiDAR-only once scans span this long (s, scan time) without an IMU sample; below lio.max_queued_scans scan periods [0.0 .. 60.0]
  no_imu_after_s: 1.0
  # LiDAR-only: random walk of the velocity, m/s^2/sqrt(Hz) (how fast the rig may change speed) [> 0.0]
  cv_velocity_walk_m_s2_sqrt_hz: 1.0
  # LiDAR-only: random walk of the angular rate, rad/s^2/sqrt(Hz) (how fast the rig may change its turn rate) [> 0.0]
  cv_angular_rate_walk_rad_s2_sqrt_hz: 1.0
  # LiDAR-only: initial 1-sigma of the velocity (m/s; the first scan's motion is unknown) [> 0.0]
  cv_init_velocity_sigma_m_s: 0.5
  # LiDAR-only: initial 1-sigma of the angular rate, rad/s [> 0.0]
  cv_init_angular_rate_sigma_rad_s: 0.5
  # LiDAR-only: deskew-and-update passes per scan (each further pass deskews with the twist the previous one estimated); 1: the prediction's only [1 .. 4]
  cv_deskew_passes: 2
  # LiDAR-only: step (s) of the predicted pose track the deskew and the fusion read [1e-04 .. 1.0]
  cv_step_s: 0.01
  # Static IMU time (s) needed to initialise gravity and gyro bias before tracking starts [0.05 .. 60.0]
  init_duration_s: 1.0
  # Initialisation waits while the per-axis std of the angular rate (rad/s) is above this (moving) [> 0.0]
  init_max_gyro_std_rad_s: 0.05
  # Initialisation waits while the per-axis std of the specific force (m/s^2) is above this (moving) [> 0.0]
  init_max_acc_std_m_s2: 0.3
  # Initialisation waits while the mean angular rate (rad/s) of the window's newer half differs from the older half's by more than this on an axis (a smooth start of motion) [> 0.0]
  init_max_gyro_change_rad_s: 0.02
  # Initialisation waits while the mean specific force (m/s^2) of the window's newer half differs from the older half's by more than this on an axis [> 0.0]
  init_max_acc_change_m_s2: 0.1
  # A mean specific force below this (m/s^2) during initialisation: not at rest or a bad IMU [1.0 .. 20.0]
  init_gravity_min_m_s2: 9.0
  # A mean specific force above this (m/s^2) during initialisation: not at rest or a bad IMU [1.0 .. 20.0]
  init_gravity_max_m_s2: 10.6
  # Initial 1-sigma of the rotation error after initialisation, rad [> 0.0]
  init_rotation_sigma_rad: 0.01
  # Initial 1-sigma of the velocity error, m/s [> 0.0]
  init_velocity_sigma_m_s: 0.05
  # Initial 1-sigma of the gyroscope bias, rad/s [> 0.0]
  init_gyro_bias_sigma_rad_s: 0.01
  # Initial 1-sigma of the accelerometer bias, m/s^2 [> 0.0]
  init_acc_bias_sigma_m_s2: 0.05
  # Initial 1-sigma of the gravity vector, m/s^2 [> 0.0]
  init_gravity_sigma_m_s2: 0.2
  # Estimate the LiDAR-IMU extrinsic online (false: the rig file's T_imu_lidar is taken as exact) [true or false]
  estimate_extrinsic: false
  # Prior 1-sigma of the extrinsic rotation when estimated, rad [> 0.0]
  extrinsic_rotation_sigma_rad: 0.02
  # Prior 1-sigma of the extrinsic translation when estimated, m [> 0.0]
  extrinsic_translation_sigma_m: 0.02
  # Nearest map points a plane is fitted to, per scan point [3 .. 64]
  plane_neighbours: 5
  # The farthest of those neighbours beyond this (m): no plane for that point [> 0.0]
  plane_max_neighbour_distance_m: 1.5
  # A neighbour farther than this (m) from the fitted plane: the patch is not planar, no residual [> 0.0]
  plane_fit_max_distance_m: 0.1
  # Outlier rejection: FAST-LIO's score 1 - 0.9 |r| / sqrt(|p|) must exceed this (0 .. 1) [0.0 .. 1.0]
  plane_min_score: 0.9
  # Measurement noise of one point-to-plane residual, m (range noise + plane fit) [> 0.0]
  point_to_plane_sigma_m: 0.03
  # Iterated EKF iterations per scan at most [1 .. 50]
  max_iterations: 4
  # Converged when the rotation increment (rad) is below this (and the translation's below its own) [> 0.0]
  convergence_rotation_rad: 1e-04
  # Converged when the translation increment (m) is below this (and the rotation's below its own) [> 0.0]
  convergence_translation_m: 0.001
  # Nearest neighbours are searched again once an iterate rotated this far (rad) since the last search [> 0.0]
  reassociate_rotation_rad: 0.005
  # Nearest neighbours are searched again once an iterate moved this far (m) since the last search [> 0.0]
  reassociate_translation_m: 0.05
  # Smallest normalised eigenvalue (0 .. 1) of the pose information below which a direction is not updated and the status is DEGENERATE (a wall-only view, a long corridor) [0.0 .. 1.0]
  degenerate_min_eigenvalue: 3e-04
  # An estimated speed above this (m/s) is divergence: DIVERGED, then re-initialisation [> 0.0]
  diverge_max_speed_m_s: 10.0
  # A gyroscope bias estimate above this (rad/s) is divergence [> 0.0]
  diverge_max_gyro_bias_rad_s: 0.2
  # An accelerometer bias estimate above this (m/s^2) is divergence [> 0.0]
  diverge_max_acc_bias_m_s2: 2.0
  # A scan with fewer valid residuals is a poor scan (see lio.diverge_max_poor_scans) [0 .. 1000000]
  diverge_min_residuals: 30
  # This many poor scans in a row is divergence [1 .. 1000000]
  diverge_max_poor_scans: 20
  # IMU window (s) of the zero-velocity (stationary) test [0.05 .. 10.0]
  stationary_window_s: 0.5
  # Stationary only while the per-axis std of the angular rate (rad/s) is below this [> 0.0]
  stationary_max_gyro_std_rad_s: 0.01
  # Stationary only while the per-axis std of the specific force (m/s^2) is below this [> 0.0]
  stationary_max_acc_std_m_s2: 0.05
  # Stationary only while the estimated speed (m/s) is below this [> 0.0]
  stationary_max_speed_m_s: 0.05
  # Stationary only while the bias-corrected mean angular rate (rad/s) is below this (a turn on the spot is motion) [> 0.0]
  stationary_max_rate_rad_s: 0.02
  # Hysteresis: the flag clears only once a measure exceeds its threshold times this [1.0 .. 100.0]
  stationary_exit_factor: 2.0
  # Scans waiting for IMU coverage beyond this are dropped, oldest first (counted) [1 .. 10000]
  max_queued_scans: 20
fusion:
  # Run the thermal fusion (needs lio.enabled): temperatures on thermolio/cloud, the thermal voxel map, thermolio/map_tile; without a camera the scans pass through unpainted [true or false]
  enabled: true
  # Thermal frames queued in front of the fusion (and held waiting for their scans); when full the oldest is dropped (counted in Health as queue 'fusion/frames'); a replay waits once it is half full [4 .. 100000]
  frame_queue_capacity: 100
  # Scans queued between the LIO and the fusion; when full the oldest is dropped (queue 'fusion/scans') [2 .. 100000]
  scan_queue_capacity: 20
  # A scan waits at most this long (s, wall time) for the thermal frames around it; with no frame for this long the camera counts as absent and scans go out unpainted at once [0.01 .. 60.0]
  camera_timeout_s: 0.5
  # A thermal frame paints the LiDAR points measured within +-window_s/2 of its exposure, seconds (0.1 at 50 Hz: ~5 observations per point) [> 0.0 and <= 1.0]
  window_s: 0.1
  # Occlusion z-buffer cell, pixels: the projected points are sparse, so the nearest depth is kept per cell [1 .. 64]
  zbuffer_cell_px: 8
  # The nearest depth over (2n+1)^2 cells decides visibility: conservative at silhouettes (0: own cell only) [0 .. 8]
  zbuffer_dilate_cells: 1
  # A point is visible when its depth <= the nearest depth + this (m) + occlusion_tolerance_relative x depth [0.0 .. 5.0]
  occlusion_tolerance_m: 0.1
  # Depth-proportional part of the occlusion tolerance (0 .. 1): surfaces seen at an angle within a cell [0.0 .. 1.0]
  occlusion_tolerance_relative: 0.02
  # Mixed pixels: a point whose image neighbourhood of this radius (px) steps by more than edge_guard_step_k is not painted from that frame (sky behind an edge); 0: off [0 .. 8]
  edge_guard_px: 2
  # Largest step of the image within edge_guard_px of a painted point, kelvin (defects and cracks step by a few K, the sky behind an edge by 10-20 K) [> 0.0]
  edge_guard_step_k: 5.0
  # Emissivity of surfaces whose material is unknown, (0, 1] (concrete 0.94, brick 0.93) [> 0.0 and <= 1.0]
  emissivity: 0.95
  # Apparent temperature of the surroundings the surfaces reflect, degC [-100.0 .. 300.0]
  reflected_temperature_c: 20.0
  # Surfaces facing up (normal within 60 deg of vertical: roads, decks) reflect the sky: corrected with sky_temperature_c instead of reflected_temperature_c [true or false]
  reflect_sky_on_upward_surfaces: false
  # Apparent temperature of the sky (a clear sky is 10-20 K below the air), degC; used with reflect_sky_on_upward_surfaces [-100.0 .. 300.0]
  sky_temperature_c: 0.0
  # Points closer to the camera than this (m) receive no temperature (the rig, the operator) [0.0 .. 10000.0]
  min_range_m: 0.5
  # Points farther from the camera than this (m) receive no temperature; above fusion.min_range_m [> 0.0 and <= 1e+05]
  max_range_m: 60.0
  # Views at more than this angle from the surface normal are rejected, degrees [> 0.0 and <= 90.0]
  max_incidence_deg: 75.0
  # Pixels this close to the image border are rejected; the weight ramps up over the next 4x this, pixels [0.0 .. 99.0]
  border_margin_px: 4.0
  # Motion blur weight 1 / (1 + (|omega| / this)^2): the angular rate (rad/s) that halves an observation's weight [> 0.0]
  blur_rate_scale_rad_s: 1.0
  # Support of the per-point surface normal (a plane fit per voxel of this size, m) for the incidence angle [0.02 .. 5.0]
  normal_voxel_m: 0.25
  # Voxel edge of the thermal map, metres [0.001 .. 1.0]
  voxel_size_m: 0.02
  # Finer voxel edge (m) while the LIO reports the rig stationary (fixed-view dense mode); at most fusion.voxel_size_m [0.001 .. 1.0]
  stationary_voxel_size_m: 0.005
  # Edge of the cubic tiles the map is cut into for thermolio/map_tile, metres [0.5 .. 100.0]
  tile_size_m: 4.0
  # Bounded memory: beyond this many voxels new voxels are refused (counted, logged); existing ones keep being updated (30 M is ~2 GB) [1000 .. 2000000000]
  max_voxels: 30000000
  # Write the thermal map here at exit (.ply, .pcd, .las or .csv by extension) and the map itself as MAP.tlmap beside it; empty: only on `save` (--map-out) [empty or a file ending in .ply, .pcd, .las or .csv]
  map_file: ""
map:
  # Rounds per second on thermolio/map_tile: each sends the changed map tiles, longest-waiting first, within map.tile_budget_kbit_s, Hz [0.01 .. 100.0]
  tile_rate_hz: 1.0
  # Bandwidth of thermolio/map_tile, kbit/s of encoded tiles: changed tiles beyond it wait for the next rounds (unused budget carries over one round; a tile larger than a round still goes, paid from the next); at exit every pending tile is sent [10.0 .. 1e+06]
  tile_budget_kbit_s: 2500.0
  # Live map tiles carry every voxel statistic (std, min, max, observations, first/last time: ~9.6 B per voxel); false: position and temperature only (~2.8 B). The saved map keeps them all [true or false]
  tile_statistics: false
preview:
  # Previews per second (wall clock) on thermolio/thermal_image, of the frames the camera delivers (at most its frame rate), Hz; 0: none published [0.0 or 0.1 .. 60.0]
  rate_hz: 4.0
  # Encoding of the preview: png (8-bit grey, lossless) or jpeg (smaller, preview.jpeg_quality) [one of: png, jpeg]
  encoding: png
  # JPEG quality of the preview, 1 .. 100 (with preview.encoding jpeg) [1 .. 100]
  jpeg_quality: 85
  # Temperatures mapped to grey 0 and 255: auto (each frame's preview.auto_percentile .. 100 - auto_percentile of its pixels, at least preview.min_span_k wide) or fixed (preview.min_temperature_c .. max_temperature_c) [one of: auto, fixed]
  range: auto
  # With preview.range auto: grey 0 is this percentile of the frame's temperatures, 255 the (100 - this) percentile, percent [0.0 <= x < 50.0]
  auto_percentile: 1.0
  # With preview.range auto: a frame's range is widened about its middle to at least this span, kelvin [0.01 .. 1000.0]
  min_span_k: 1.0
  # With preview.range fixed (and for a frame without a convertible pixel): the temperature of grey 0, degC [-273.0 .. 2000.0]
  min_temperature_c: -20.0
  # The temperature of grey 255 with preview.range fixed, degC; above preview.min_temperature_c [-273.0 .. 2000.0]
  max_temperature_c: 60.0
  # The preview is the frame reduced by this factor in each direction (the mean temperature of each block of n x n pixels); 1: full size [1 .. 8]
  downscale: 1
calibration:
  online:
    # Refine T_cam_lidar online: thermal edges of the running frames against the LiDAR edges of the LIO's cloud (needs fusion.enabled and a camera) [true or false]
    enabled: false
    # What a refined rig does: propose (it waits in calib-show until calib-accept-online puts it in force) or apply (in force at once, as a new revision calib-rollback undoes) [one of: propose, apply]
    mode: propose
    # Niceness of the refinement's thread: the LIO and the fusion come first [0 .. 19]
    thread_nice: 10
    # Tracked scans queued for the refinement at most (the oldest is dropped beyond; a replay waits while it is half full) [1 .. 100000]
    scan_queue_capacity: 64
    # A thermal frame becomes a view at most this often, seconds of data [0.1 .. 600.0]
    keyframe_interval_s: 2.0
    # Each view's LiDAR edges come from the LIO's points within +-half this of the frame's exposure, seconds [0.1 .. 10.0]
    cloud_window_s: 2.0
    # A frame becomes a view only when the rig moved at least this far since the last view (or turned min_keyframe_rotation_deg), metres [>= 0.0]
    min_keyframe_motion_m: 0.3
    # ... or turned at least this far, degrees [>= 0.0]
    min_keyframe_rotation_deg: 10.0
    # A solve uses the newest this many views (older ones are dropped) [2 .. 200]
    window_views: 12
    # No solve before this many views with LiDAR and thermal edges [1 .. 200]
    min_views: 4
    # Each view contributes at most this many LiDAR edge points (evenly thinned) [10 .. 1000000]
    max_edge_points_per_view: 1500
    # A correction is significant beyond this many of the solve's standard deviations [> 0.0]
    significance_sigma: 3.0
    # Corrections that rotate less than this (and move less than min_change_m) are never proposed, degrees [>= 0.0]
    min_change_deg: 0.1
    # Corrections that move less than this (and rotate less than min_change_deg) are never proposed, metres [>= 0.0]
    min_change_m: 0.005
    # Consecutive significant solves that must agree before a proposal [1 .. 100]
    confirmations: 2
    # Confirming solves agree within this many standard deviations [> 0.0]
    agreement_sigma: 3.0
    # Write each view's figures (thermal edges, LiDAR depth and edges through the rig in force) into this folder as view-N_*.png; empty: none
    figures_directory: ""
    # The coarse rotation search spans +-this about the rig in force in steps of a tenth of it, degrees (overrides solver.coarse_*; 0: none) [0.0 .. 10.0]
    coarse_search_range_deg: 0.0
    # Match radius of each stage of the online solve, pixels, never growing (overrides solver.match_radius_px) [every item > 0.0]
    match_radius_px: [12.0, 8.0, 5.0]
    # Least fraction of the views' edge points inside the image that must match at the last radius (overrides solver.min_match_fraction online) [0.0 .. 1.0]
    min_match_fraction: 0.3
    # The translation in force as a prior, 1 sigma per axis, metres (overrides solver.prior_translation_sigma_m online; small: the translation is held) [> 0.0]
    prior_translation_sigma_m: 5e-04
    # A solve rotating the rig in force by more than this is refused (recalibrate offline), degrees [> 0.0]
    max_correction_deg: 2.0
    # A solve moving the rig in force by more than this is refused (recalibrate offline), metres [> 0.0]
    max_correction_m: 0.05
    # A solve whose RMS point-to-line residual exceeds this is refused (poor fit), pixels [> 0.0]
    max_rms_residual_px: 1.0
    lidar_edges:
      beam_cells:
        # Azimuth and elevation bin of the beam cells, degrees [> 0.0 and <= 10.0]
        cell_size_deg: 0.2
        # A larger jump between the sorted ranges of a cell starts another surface, metres [> 0.0]
        range_gap_m: 0.1
        # A cell's range cluster with fewer points is dropped (stray returns) [at least 1]
        min_points: 3
      # Voxel edge of the beam-cell means' voxelisation, metres [> 0.0]
      voxel_size_m: 0.03
      # Normals from the neighbours within this radius, metres; at least voxel_size_m [> 0.0]
      normal_radius_m: 0.09
      # Neighbours region growing looks at per point [at least 3]
      region_neighbours: 20
      # Region growing joins neighbours whose normals differ by less than this, degrees [> 0.0]
      smoothness_threshold_deg: 4.0
      # A region grows on only from points whose curvature is below this [> 0.0]
      curvature_threshold: 0.03
      # A region becomes a plane with at least this many voxels (inliers) [at least 3]
      min_plane_points: 80
      # Voxels farther than this from a region's least-squares plane are dropped, metres [> 0.0]
      plane_inlier_distance_m: 0.03
      # A region is a plane when its inliers' RMS distance is below this, metres [> 0.0]
      max_plane_rms_m: 0.012
      # Only planes meeting at more than this angle (and less than 180 minus it) make an edge, degrees [0.0 < x < 90.0]
      min_plane_angle_deg: 30.0
      # Depth continuity: scan points within this of a plane support it beside the line, metres [> 0.0]
      support_inlier_distance_m: 0.03
      # Depth continuity: the band beside the line starts at least this far from it, metres [> 0.0]
      support_band_start_m: 0.03
      # Depth continuity: width of the band beside the line, metres [> 0.0]
      support_band_m: 0.15
      # Plane pairs whose inliers come no closer than this to their line are not examined, metres [> 0.0]
      pair_search_distance_m: 0.5
      # The line is scanned for support in bins of this length, metres [> 0.0]
      support_bin_m: 0.04
      # Support gaps along the line up to this long are bridged, metres [>= 0.0]
      max_gap_m: 0.12
      # Kept stretches of a line are at least this long, metres [> 0.0]
      min_edge_length_m: 0.3
      # Edge points are sampled this far apart along each kept stretch, metres [> 0.0]
      sample_spacing_m: 0.02
    thermal_edges:
      # Temperatures below this percentile of the image are clipped to it, % [0.0 <= x < 50.0]
      clip_low_pct: 0.5
      # Temperatures above this percentile of the image are clipped to it, % [50.0 < x <= 100.0]
      clip_high_pct: 99.5
      # Sigma of the Gaussian smoothing before the gradients, pixels (0: none) [0.0 .. 20.0]
      smoothing_sigma_px: 1.0
      # Canny's high threshold is this percentile of the image's gradient magnitudes, % [0.0 < x < 100.0]
      high_threshold_pct: 90.0
      # Canny's low threshold as a fraction of the high one [> 0.0 and <= 1.0]
      low_high_ratio: 0.4
      # Floor of both Canny thresholds, kelvin per pixel [> 0.0]
      min_gradient_k_per_px: 0.1
      # Least temperature difference across an edge pixel, kelvin [>= 0.0]
      min_contrast_k: 0.5
      # The contrast is taken between the two sides this far along the gradient, pixels [> 0.0 and <= 20.0]
      contrast_offset_px: 2.5
      # Connected edge segments with fewer pixels are dropped [at least 1]
      min_segment_length_px: 15
      # Edge pixels this close to the image border or a non-finite pixel are dropped, pixels [at least 1]
      border_margin_px: 3
      # Locate each edge pixel to a fraction of a pixel along its gradient [true or false]
      subpixel: true
    solver:
      # Weigh each residual by its own variance (the LiDAR/pixel noise model); false: the unweighted point-to-line baseline [true or false]
      use_noise_model: true
      # Pixel noise of a thermal edge, 1 sigma (sigma_I of Eq. 10), pixels [> 0.0]
      pixel_sigma_px: 1.5
      noise:
        # LiDAR bearing noise, 1 sigma on the unit sphere (Eq. 6), radians [>= 0.0]
        bearing_sigma_rad: 0.0017
        # LiDAR range noise, 1 sigma (Eq. 7), metres [>= 0.0]
        range_sigma_m: 0.02
      # Match radius of each stage, pixels: one stage per radius, never growing (wide radii pull a poor start in, narrow ones keep the close, right matches) [every item > 0.0]
      match_radius_px: [30.0, 20.0, 10.0, 5.0]
      matching:
        # Thermal edge pixels the line of a match is fitted through (kappa of Eq. 5) [2 .. 100]
        k_neighbours: 5
        # Largest angle between the projected LiDAR edge and the image line, degrees [> 0.0 and <= 90.0]
        max_direction_angle_deg: 15.0
        # Largest RMS distance of the neighbours from their line, pixels (collinearity) [> 0.0]
        max_line_thickness_px: 1.0
        # Chord along the LiDAR edge whose projection gives its image direction, metres [> 0.0]
        direction_step_m: 0.05
      # Levenberg-Marquardt iterations per stage at most [1 .. 1000]
      max_iterations: 30
      # A stage ends when its step rotates less than this, radians (and moves less than step_tolerance_m) [> 0.0]
      step_tolerance_rad: 1e-07
      # A stage ends when its step moves less than this, metres (and rotates less than step_tolerance_rad) [> 0.0]
      step_tolerance_m: 1e-06
      # Huber threshold in standard deviations of each residual (0: plain least squares) [>= 0.0]
      huber_threshold_sigma: 2.0
      # Matches whose normalised residual exceeds this many robust standard deviations (1.4826 x MAD) are dropped each iteration (0: keep all) [>= 0.0]
      outlier_gate_mad: 5.0
      # The outlier gate never drops a match within this many of its own standard deviations [> 0.0]
      outlier_floor_sigma: 1.0
      # The initial guess as a weak prior on the rotation, 1 sigma per axis, degrees (0: none) [>= 0.0]
      prior_rotation_sigma_deg: 5.0
      # The initial guess as a weak prior on the translation, 1 sigma per axis, metres (0: none) [>= 0.0]
      prior_translation_sigma_m: 0.2
      # Search a grid of rotations about the initial guess before the fine solve (a CAD guess a few degrees off among parallel edges needs it) [true or false]
      coarse_search: true
      # The coarse search's grid spans +-this about each axis, degrees (0: no search; at most 30) [>= 0.0]
      coarse_rotation_range_deg: 10.0
      # Step of the coarse search's grid, degrees (refined at a quarter of it); at least coarse_rotation_range_deg / 15 [> 0.0]
      coarse_rotation_step_deg: 0.7
      # Fewer matches in any stage: refused (six unknowns) [at least 6]
      min_matches: 30
      # Least fraction of the edge points inside the image that match at the last radius [0.0 .. 1.0]
      min_match_fraction: 0.6
      # Least ratio of the smaller to the larger eigenvalue of the image lines' normals' second moment (edges in one direction only: degenerate) [0.0 .. 1.0]
      min_direction_spread: 0.05
      # A result whose rotation is less certain than this, 1 sigma per axis, degrees: degenerate [> 0.0]
      max_rotation_sigma_deg: 0.5
      # A result whose translation is less certain than this, 1 sigma per axis, metres: degenerate [> 0.0]
      max_translation_sigma_m: 0.05
      # A result rotated further than this from the initial guess, degrees: diverged [> 0.0]
      max_correction_deg: 15.0
      # A result moved further than this from the initial guess, metres: diverged [> 0.0]
      max_correction_m: 0.5
