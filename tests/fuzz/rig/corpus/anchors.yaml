version: "1"
lidar: &l {model: avia, fixed_offset_s: 0.0}
camera: *l
extrinsics: {T_cam_lidar: {translation_m: [0, 0, 0], rotation_xyzw: [0, 0, 0, 1]}}
