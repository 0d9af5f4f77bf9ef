# Targetless LiDAR-thermal extrinsic calibration scene (paper §3.3, issue 6): a yard in front of a wall in
# the late-morning sun, full of flat faces that meet at edges in many image directions - a pilaster, a
# window with a protruding frame, steps against the wall, a crate, a cabinet and a column turned to the
# view, a tilted concrete block, a board leaning on the wall. Faces differ in temperature (materials, and the sun
# heating each face by its orientation: tops and south/east faces warm, west faces shaded), so the
# thermal edges coincide with the geometric ones.
# Viewed by sim/trajectories/calib-tripod.yaml from (0, 0, 1.5) looking north (+x); everything the edges
# use lies within the Avia's 70 deg horizontal field at 3..7 m.
# Objects cast no shadows (casts_shadow: false): a shadow on the ground is a thermal edge without a
# LiDAR edge; real scenes have them and the matcher rejects most, but here the figures should measure
# the calibration, not the scene's distractors.
# Format: sim/scenes/README.md. World: x north, y west, z up, metres; the wall's face is x = 7, facing -x.
name: calibration
location:
  latitude_deg: 31.3
  longitude_deg: 120.7
  day_of_year: 200
  utc_offset_h: 8
  world_x_bearing_deg: 0   # x north, y west: the late-morning sun (south-east) lights -x and -y faces
ambient_temperature_c: [[5, 26.0], [9, 28.5], [14.5, 33.0], [18, 31.5], [22, 28.5]]
sky_temperature_c: [[5, 12.0], [14, 16.0], [22, 14.0]]

materials:
  asphalt:
    emissivity: 0.95
    reflectivity: 0.12
    temperature_c: [[5.5, 27.0], [10, 30.0], [15, 35.0], [22, 30.0]]
    sun_response_c: 20
  concrete:
    emissivity: 0.94
    reflectivity: 0.35
    temperature_c: [[5.5, 26.8], [9, 28.0], [15, 32.5], [19, 32.0], [23, 29.3]]
    sun_response_c: 14
  brick:
    emissivity: 0.92
    reflectivity: 0.30
    temperature_c: [[5.5, 25.5], [9, 26.8], [15.5, 31.0], [19.5, 30.5], [23, 28.0]]
    sun_response_c: 12
  glass:
    emissivity: 0.90
    reflectivity: 0.06
    specular: true
    temperature_c: [[5, 26.0], [14.5, 32.0], [22, 28.0]]
    sun_response_c: 5
  white_paint:             # window frame, leaning board: reflects most of the sun
    emissivity: 0.91
    reflectivity: 0.70
    temperature_c: [[5.5, 24.0], [14.5, 30.0], [22, 26.0]]
    sun_response_c: 6
  wood:
    emissivity: 0.90
    reflectivity: 0.45
    temperature_c: [[5.5, 24.5], [14.5, 31.0], [22, 27.0]]
    sun_response_c: 10
  painted_steel:
    emissivity: 0.90
    reflectivity: 0.40
    temperature_c: [[5.5, 22.0], [14.5, 34.0], [22, 25.0]]
    sun_response_c: 16

surfaces:
  - {name: ground, material: asphalt, shape: plane, size_m: [30, 30], position_m: [6, 0, 0]}
  # Wall 0.4 m thick, front face x = 7, y in [-6, 6], 4 m high.
  - {name: wall, material: concrete, shape: box, size_m: [0.4, 12, 4], position_m: [7.2, 0, 2.0]}
  # Brick pilaster standing 0.4 m out of the wall: two vertical concave edges with the wall, one with the ground.
  - {name: pilaster, material: brick, shape: box, size_m: [0.4, 0.6, 4], position_m: [6.8, -1.8, 2.0], casts_shadow: false}
  # Window y 0.6 .. 2.4, z 1.2 .. 2.6: glass 1 cm in front of the wall (mirrors the cold sky and the yard)
  # in a white frame of bars standing 0.15 m out of the wall (a deeper sill).
  - {name: window, material: glass, shape: plane, size_m: [1.4, 1.8], position_m: [6.99, 1.5, 1.9], rotation_deg: [0, -90, 0]}
  - {name: frame_top, material: white_paint, shape: box, size_m: [0.15, 2.04, 0.12], position_m: [6.925, 1.5, 2.66], casts_shadow: false}
  - {name: frame_sill, material: white_paint, shape: box, size_m: [0.25, 2.24, 0.12], position_m: [6.875, 1.5, 1.14], casts_shadow: false}
  - {name: frame_left, material: white_paint, shape: box, size_m: [0.15, 0.12, 1.4], position_m: [6.925, 2.46, 1.9], casts_shadow: false}
  - {name: frame_right, material: white_paint, shape: box, size_m: [0.15, 0.12, 1.4], position_m: [6.925, 0.54, 1.9], casts_shadow: false}
  # Three concrete steps against the wall, y -4.2 .. -2.6: horizontal convex and concave edges.
  - {name: step_1, material: concrete, shape: box, size_m: [1.2, 1.6, 0.3], position_m: [6.4, -3.4, 0.15], casts_shadow: false}
  - {name: step_2, material: concrete, shape: box, size_m: [0.8, 1.6, 0.3], position_m: [6.6, -3.4, 0.45], casts_shadow: false}
  - {name: step_3, material: concrete, shape: box, size_m: [0.4, 1.6, 0.3], position_m: [6.8, -3.4, 0.75], casts_shadow: false}
  # A wooden crate and a steel cabinet turned so that two faces of each are seen at about 45 deg: vertical
  # corners, and oblique top and foot edges.
  - {name: crate, material: wood, shape: box, size_m: [1.0, 1.0, 1.0], position_m: [4.0, 1.3, 0.5], rotation_deg: [0, 0, -27], casts_shadow: false}
  - {name: cabinet, material: painted_steel, shape: box, size_m: [0.8, 1.0, 1.4], position_m: [5.0, -0.6, 0.7], rotation_deg: [0, 0, 38], casts_shadow: false}
  # A free-standing brick column turned likewise (a tall vertical corner).
  - {name: column, material: brick, shape: box, size_m: [0.5, 0.5, 2.4], position_m: [5.2, 2.6, 1.2], rotation_deg: [0, 0, -18], casts_shadow: false}
  # A concrete block tilted on all three axes (partly sunk into the ground): edges in oblique directions.
  - {name: tilted_block, material: concrete, shape: box, size_m: [0.6, 1.0, 0.5], position_m: [3.2, -0.8, 0.3], rotation_deg: [10, 15, 20], casts_shadow: false}
  # A board leaning on the wall at 20 deg: its foot meets the ground in a concave edge.
  - {name: board, material: white_paint, shape: box, size_m: [0.06, 0.9, 2.2], position_m: [6.55, 3.6, 1.03], rotation_deg: [0, 20, 0], casts_shadow: false}
