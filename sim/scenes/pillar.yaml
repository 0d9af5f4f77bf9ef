# Occlusion test scene (issue 5, section 5): a brick wall with two steel columns standing 2.2-2.5 m in front
# of it, at night, when the thin columns have cooled well below the massive wall (about 7 degC apart at
# 22:00). A point of the wall hidden behind a column in a camera view must not take the column's
# temperature; tests/bench/fusion_accuracy counts the wall voxels that did.
# Format: sim/scenes/README.md. World: x east, y north, z up, metres; the wall's face is x = 10, facing -x.
name: pillar
location:
  latitude_deg: 31.3
  longitude_deg: 120.7
  day_of_year: 200
  utc_offset_h: 8
  world_x_bearing_deg: 90
ambient_temperature_c: [[5, 26.0], [9, 28.5], [14.5, 33.0], [18, 31.5], [22, 28.5]]
sky_temperature_c: [[5, 14.0], [14, 19.0], [22, 16.0]]

materials:
  brick:                   # massive: still warm from the day at 22:00 (about 29.7 degC)
    emissivity: 0.92
    reflectivity: 0.35
    temperature_c: [[5.5, 27.0], [9, 28.3], [15.5, 33.0], [19.5, 32.0], [23, 29.5]]
    sun_response_c: 14
  painted_steel:           # thin columns radiate to the clear sky and cool fast after sunset (about 23 degC)
    emissivity: 0.90
    reflectivity: 0.40
    temperature_c: [[5.5, 21.0], [14.5, 34.0], [19, 27.0], [22, 23.0]]
    sun_response_c: 12
  paving:
    emissivity: 0.92
    reflectivity: 0.30
    temperature_c: [[5.5, 26.5], [15, 33.0], [23, 29.0]]
    sun_response_c: 16

surfaces:
  - {name: ground, material: paving, shape: plane, size_m: [30, 30], position_m: [5, 0, 0]}
  # Wall 0.4 m thick, front face x = 10, y in [-8, 8], z in [0, 5].
  - {name: wall, material: brick, shape: box, size_m: [0.4, 16, 5], position_m: [10.2, 0, 2.5]}
  # Short return walls at both ends (x 7 .. 10): they give the LIO something along y.
  - {name: return_south, material: brick, shape: box, size_m: [3.0, 0.4, 5], position_m: [8.5, -8.2, 2.5]}
  - {name: return_north, material: brick, shape: box, size_m: [3.0, 0.4, 5], position_m: [8.5, 8.2, 2.5]}
  # Columns: round one 2.5 m and square one 2.2 m in front of the wall, 4.5 m high.
  - {name: pillar_round, material: painted_steel, shape: cylinder, radius_m: 0.25, height_m: 4.5, segments: 32, position_m: [7.5, -2.0, 2.25]}
  - {name: pillar_square, material: painted_steel, shape: box, size_m: [0.4, 0.4, 4.5], position_m: [7.8, 2.5, 2.25]}

defects:
  # A damp patch on the wall between the columns: hidden behind one of them in part of the views.
  - {kind: moisture, surface: wall, centre_m: [10.0, 0.4, 1.3], radius_m: 0.4, edge_softness_m: 0.15, delta_t_c: -2.0, normal: [-1, 0, 0]}
