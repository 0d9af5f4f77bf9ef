# A long, plain concrete retaining wall beside a footpath and a road, holding up a grass cut slope
# (Suzhou, summer evening): the classic degenerate case for a LiDAR odometry. Seen from the path, the wall,
# its coping, the slope above it and the ground are all planes parallel to y, so a move along the wall
# (y) is unobservable from the geometry; only the 2 cm expansion joints every 8 m and the short weep-hole
# pipes every 4 m (5 cm radius, 15 cm proud) break it, and barely. Its ends are out of view of a walk
# along its middle 40 m. Defects: a wet streak under a weep hole, a leaking expansion joint, a crack, a
# delamination under the coping and rising damp at the foot.
# Format: sim/scenes/README.md. World: x east, y north, z up, metres, ground z = 0. The wall's face is
# x = 8, y -28 .. 28, z 0 .. 4, facing -x (west).
name: retaining-wall
location:
  latitude_deg: 31.3
  longitude_deg: 120.7
  day_of_year: 200
  utc_offset_h: 8          # China Standard Time
  world_x_bearing_deg: 90  # x east, y north: the wall runs north-south and faces west
ambient_temperature_c: [[5, 26.0], [9, 28.5], [14.5, 33.0], [18, 31.5], [22, 28.5]]
sky_temperature_c: [[5, 14.0], [14, 19.0], [22, 16.0]]

materials:
  concrete:                # the wall: massive, with wet fill behind it; still warm from the afternoon sun at night
    emissivity: 0.94
    reflectivity: 0.35
    temperature_c: [[5.5, 26.5], [9, 27.6], [15.5, 32.0], [19.5, 31.6], [23, 29.0]]
    sun_response_c: 15
  asphalt:
    emissivity: 0.95
    reflectivity: 0.12
    temperature_c: [[5.5, 27.5], [9, 29.5], [14.5, 36.0], [19, 34.0], [23, 31.0]]
    sun_response_c: 22
  paving:                  # the footpath's concrete slabs and the kerb
    emissivity: 0.93
    reflectivity: 0.30
    temperature_c: [[5.5, 26.5], [15, 33.0], [23, 29.0]]
    sun_response_c: 16
  gravel:                  # the drainage strip at the wall's foot
    emissivity: 0.93
    reflectivity: 0.28
    temperature_c: [[5.5, 25.8], [15, 31.0], [23, 27.8]]
    sun_response_c: 14
  grass:
    emissivity: 0.97
    reflectivity: 0.45
    temperature_c: [[5, 24.5], [14, 31.0], [22, 26.5]]
    sun_response_c: 6
  pvc:                     # weep-hole pipes: thin, follow the air
    emissivity: 0.92
    reflectivity: 0.50
    temperature_c: [[5.5, 25.5], [14.5, 33.5], [22, 28.0]]
    sun_response_c: 10

surfaces:
  # Ground, west to east: grass verge, the road (x -5 .. 2.85), a kerb, the footpath (x 3 .. 7.6), a gravel
  # drainage strip (x 7.6 .. 8) at the wall's foot.
  - {name: verge, component: ground, material: grass, shape: plane, size_m: [10, 80], position_m: [-10, 0, 0]}
  - {name: road, component: ground, material: asphalt, shape: plane, size_m: [7.85, 80], position_m: [-1.075, 0, 0]}
  - {name: kerb, component: ground, material: paving, shape: box, size_m: [0.15, 80, 0.12], position_m: [2.925, 0, 0.06]}
  - {name: footpath, component: ground, material: paving, shape: plane, size_m: [4.6, 80], position_m: [5.3, 0, 0]}
  - {name: drain_strip, component: ground, material: gravel, shape: plane, size_m: [0.4, 80], position_m: [7.8, 0, 0]}

  # The wall: seven cast panels 0.5 m thick (face x = 8), 7.98 m long with 2 cm expansion joints between
  # them at y = -20, -12, -4, 4, 12, 20; 4 m high, under a coping 0.7 m wide (x 7.9 .. 8.6, z 4 .. 4.2).
  - name: wall
    component: wall
    material: concrete
    shape: box
    size_m: [0.5, 7.98, 4.0]
    position_m: [8.25, -24, 2.0]
    repeat: {count: 7, step_m: [0, 8, 0]}
  - {name: coping, component: wall, material: concrete, shape: box, size_m: [0.7, 56, 0.2], position_m: [8.25, 0, 4.1]}
  # Weep-hole pipes every 4 m (y = -26 .. 26, clear of the joints) at z = 0.5, 15 cm proud of the face.
  - name: weep_pipes
    component: other
    material: pvc
    shape: cylinder
    radius_m: 0.05
    height_m: 0.3
    segments: 12
    position_m: [8.0, -26, 0.5]
    rotation_deg: [0, 90, 0]   # axis along x
    repeat: {count: 14, step_m: [0, 4, 0]}

  # The grass cut slope the wall holds up: from the coping's back edge (x = 8.6, z = 4.2) up at 30 deg to
  # x = 16 (z = 8.47).
  - {name: cut_slope, component: ground, material: grass, shape: plane, size_m: [8.5449, 80], position_m: [12.3, 0, 6.3364], rotation_deg: [0, -30, 0]}

defects:
  # Water running out of a weep hole (y = -10) and down the face to the drainage strip.
  - {kind: moisture, surface: wall, from_m: [8, -10, 0.42], to_m: [8, -9.95, 0.05], radius_m: 0.18, edge_softness_m: 0.1, delta_t_c: -1.6, normal: [-1, 0, 0]}
  # A leaking expansion joint (y = 4): a wet band the full height of the joint.
  - {kind: moisture, surface: wall, from_m: [8, 4.0, 3.9], to_m: [8, 4.0, 0.2], radius_m: 0.2, edge_softness_m: 0.1, delta_t_c: -1.2, normal: [-1, 0, 0]}
  # A diagonal shrinkage crack in the panel y 12 .. 20.
  - {kind: crack, surface: wall, from_m: [8, 14.5, 3.6], to_m: [8, 15.6, 1.8], width_m: 0.02, delta_t_c: -0.9, normal: [-1, 0, 0]}
  # Spalling concrete about to come away under the coping.
  - {kind: delamination, surface: wall, centre_m: [8, -15, 3.2], radius_m: 0.6, edge_softness_m: 0.2, delta_t_c: 1.0, normal: [-1, 0, 0]}
  # Rising damp along the foot of the panels either side of the joint at y = 20.
  - {kind: moisture, surface: wall, from_m: [8, 17, 0.3], to_m: [8, 23, 0.3], radius_m: 0.35, edge_softness_m: 0.2, delta_t_c: -1.4, normal: [-1, 0, 0]}
