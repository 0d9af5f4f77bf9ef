# thermolio-daemon configuration for a live simulator on this machine (loopback only):
#   thermolio-sim --scene overpass --live          # Livox Avia emulator + GigE Vision camera on 127.0.0.1
#   thermolio-daemon -c deploy/config/sim.yaml --rig deploy/config/sim-rig.yaml   # connects to both and streams
# Every key not set here keeps its default (thermolio-daemon --print-default-config lists them all).
device_id: "sim-rig"                # the rig name other programs use with --device
pipeline:
  start_on_launch: true             # acquire at once, without waiting for `thermolio-ctl start`
raw:
  publish: true                     # publish raw/lidar, raw/imu, raw/thermal (thermolio-record records them)
sensors:
  lidar:
    driver: "livox"                 # the Livox SDK1 host driver: the emulator speaks the same protocol
    broadcast_codes: []             # any broadcast code (the emulator's default is 1PQDH7600100321) ...
    device_addresses: ["127.0.0.1"] # ... from the device at 127.0.0.1, where the emulator's command socket is
    host_address: "127.0.0.1"       # our address as told to the device in the handshake; data sockets bind here
    listen_address: "127.0.0.1"     # on loopback the emulator unicasts its broadcasts to 127.0.0.1 ...
    broadcast_port: 55000           # ... port 55000 (LivoxEmulatorConfig::broadcast_port, as a real device)
    data_port: 0                    # point data to an ephemeral port (no fixed port to collide with)
    cmd_port: 0                     # command acks to an ephemeral port
    imu_port: 0                     # IMU packets to an ephemeral port
    device_command_port: 65000      # the emulator takes commands on 65000 (LivoxEmulatorConfig::command_port)
    heartbeat_period_s: 1.0         # a heartbeat a second; the emulator drops a silent host after 3 s
    reconnect_after_s: 3.0          # a simulator restarted is found again after 3 s without acks
    stall_timeout_s: 0.5            # no points for 0.5 s while connected: reported stalled
    imu_enabled: true               # the emulated Avia has the 200 Hz IMU; ask it to push
  camera:
    driver: "aravis"                # GigE Vision through Aravis: the simulator serves a real GigE camera
    ip_address: "127.0.0.1"         # open it directly at its address: no broadcast discovery (faster)
    serial_number: "TLSIM0001"      # the simulated camera's serial (GigECameraServerConfig::serial_number)
    pixel_format: "Mono16"          # raw 16-bit DN, what the simulator renders
    frame_rate_hz: 50.0             # the paper's camera rate, and the simulator's default
    width_px: 0                     # keep the camera's 640 ...
    height_px: 0                    # ... x 512
    packet_size_bytes: 8000         # large GVSP packets: far fewer datagrams on loopback (GigE helper's advice)
    stall_timeout_s: 0.5            # no frame for 0.5 s (25 frame periods): reported stalled
    lost_timeout_s: 3.0             # no frame for 3 s: the camera is closed and searched for again
    reconnect_period_s: 1.0         # search again once a second while the simulator is away
rig:
  file: ""                          # none built in: the camera needs --rig (deploy/config/sim-rig.yaml, or a run's truth/rig.yaml)
lio:
  enabled: true                     # LiDAR-inertial odometry: thermolio/pose, thermolio/cloud, the trajectory
  preset: "auto"                    # estimator defaults of the recording's / rig's LiDAR (avia, mid70, horizon)
  pose_rate_hz: 50.0                # thermolio/pose rate, IMU-propagated between scans
  publish_cloud: true               # every deskewed scan in the world frame on thermolio/cloud (Draco)
fusion:
  # A replay is meant to lose nothing, but the LIO can hand over the scans of up to half its input queue
  # (~40 at the Avia rate) faster than the fusion paints them: with 20 a loaded CI run dropped 17 of 299 scans
  # of the overpass walk (and a quiet one 1), which moved the anomaly figures. Until the LIO waits for the
  # fusion in a replay, this holds them (~0.4 MB a scan).
  scan_queue_capacity: 100
  # The simulated overpass at 12:45 (thermolio-sim's default scene and walk): what its surfaces reflect.
  # On a real site: the reflector method for the surroundings, a sky-pointed reading for the sky.
  reflected_temperature_c: 32.0     # the air under the deck (scene ambient at 12:45)
  reflect_sky_on_upward_surfaces: true  # roads and the deck's top mirror the clear sky
  sky_temperature_c: 18.5           # the scene's sky at 12:45
map:
  tile_statistics: true             # tiles carry std, min/max, observations and times: a tap in thermolio-view shows them
session:
  utc_offset_h: 8                   # the simulator's sites are at UTC+8 (their scenes' location.utc_offset_h): a saved session's local time of day
