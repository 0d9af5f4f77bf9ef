version: "1"

lidar:
  model: "avia"
  fixed_offset_s: 0.0

camera:
  serial: "TLSIM0001"
  ip: "127.0.0.1"
  fixed_offset_s: 0.0
  intrinsics:
    width_px: 640
    height_px: 512
    fx_px: 407.4127681188265
    fy_px: 397.2694873771275
    cx_px: 319.5
    cy_px: 255.5
    k1: -0.3
    k2: 0.12
    p1: 0.001
    p2: -5e-04
    k3: -0.02
  radiometry:
    gain_k: 150.0
    offset_b: -150.0
    band_min_um: 8.0
    band_max_um: 14.0
    default_emissivity: 0.95

extrinsics:
  T_cam_lidar:
    translation_m: [-0.09991644117777222, -0.029077484833647006, 0.021707248976270955]
    rotation_xyzw: [0.4991082973491365, -0.4956359707074569, 0.4973203343251205, 0.5078468047796237]
  T_imu_lidar:
    translation_m: [0.04165, 0.02326, -0.0284]
    rotation_xyzw: [0.0, 0.0, 0.0, 1.0]
