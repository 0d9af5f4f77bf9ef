# A university hall's west facade with its entrance, after the Thermo-LIO paper's second site (Suzhou).
# Geometry: /work/helpers/GEOMETRY.md; format: sim/scenes/README.md. World: x east, y north, z up, metres.
name: hall
location:
  latitude_deg: 31.3
  longitude_deg: 120.7
  day_of_year: 200
  utc_offset_h: 8
  world_x_bearing_deg: 90  # the facade (x = 12, facing -x) faces west: afternoon sun
ambient_temperature_c: [[5, 26.0], [9, 28.5], [14.5, 33.0], [18, 31.5], [22, 28.5]]
sky_temperature_c: [[5, 14.0], [14, 19.0], [22, 16.0]]

materials:
  brick:
    emissivity: 0.92
    reflectivity: 0.35
    temperature_c: [[5.5, 27.0], [9, 28.3], [15.5, 33.0], [19.5, 32.0], [23, 29.5]]
    sun_response_c: 14
  glass:                   # emissive, but it mirrors the sky and the surroundings
    emissivity: 0.90
    reflectivity: 0.06
    specular: true
    temperature_c: [[5, 26.0], [14.5, 32.0], [22, 28.0]]
    sun_response_c: 5
  concrete:
    emissivity: 0.94
    reflectivity: 0.35
    temperature_c: [[5.5, 26.8], [9, 28.0], [15, 32.5], [19, 32.0], [23, 29.3]]
    sun_response_c: 16
  painted_steel:           # lamp posts
    emissivity: 0.90
    reflectivity: 0.40
    temperature_c: [[5.5, 25.5], [14.5, 34.0], [22, 28.0]]
    sun_response_c: 12
  paving:                  # granite / ceramic tiles
    emissivity: 0.92
    reflectivity: 0.30
    temperature_c: [[5.5, 26.5], [15, 33.0], [23, 29.0]]
    sun_response_c: 16

surfaces:
  - {name: ground, component: ground, material: paving, shape: plane, size_m: [17, 40], position_m: [3.5, 0, 0]}
  # Wall 0.4 m thick; its front face is the facade x = 12, y in [-18, 18], z in [0, 9].
  - {name: facade, component: wall, material: brick, shape: box, size_m: [0.4, 36, 9], position_m: [12.2, 0, 4.5]}
  # Glass 1 cm in front of the facade. A plane's normal is local +z; pitch -90 turns it to -x, and then
  # size_m is [height (z), width (y)].
  - {name: door, component: window, material: glass, shape: plane, size_m: [2.4, 2.0], position_m: [11.99, 0, 1.8], rotation_deg: [0, -90, 0]}
  - {name: windows_g_south, component: window, material: glass, shape: plane, size_m: [1.6, 2.0], position_m: [11.99, -16.5, 1.9], rotation_deg: [0, -90, 0], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: windows_g_north, component: window, material: glass, shape: plane, size_m: [1.6, 2.0], position_m: [11.99, 4.5, 1.9], rotation_deg: [0, -90, 0], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: windows_1_south, component: window, material: glass, shape: plane, size_m: [1.6, 2.0], position_m: [11.99, -16.5, 5.0], rotation_deg: [0, -90, 0], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: windows_1_north, component: window, material: glass, shape: plane, size_m: [1.6, 2.0], position_m: [11.99, 4.5, 5.0], rotation_deg: [0, -90, 0], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: windows_1_middle, component: window, material: glass, shape: plane, size_m: [1.6, 2.0], position_m: [11.99, 0, 5.0], rotation_deg: [0, -90, 0]}
  - {name: windows_2, component: window, material: glass, shape: plane, size_m: [1.4, 2.0], position_m: [11.99, -16.5, 8.0], rotation_deg: [0, -90, 0], repeat: {count: 9, step_m: [0, 4.125, 0]}}
  # Entrance: landing 0.6 m high in front of the door, a stair down towards -x, a 1:12 ramp towards +y.
  - {name: landing, component: stair, material: concrete, shape: box, size_m: [1.5, 4.0, 0.6], position_m: [11.25, 0, 0.3]}
  - {name: stair, component: stair, material: concrete, shape: mesh, file: meshes/stair_flight.obj, position_m: [10.5, 0, 0]}
  - name: ramp
    component: ramp
    material: concrete
    shape: box
    size_m: [1.5, 7.225, 0.2]
    position_m: [11.25, 5.5917, 0.2003]
    rotation_deg: [-4.764, 0, 0]
  - {name: canopy, component: canopy, material: concrete, shape: box, size_m: [1.2, 3.0, 0.15], position_m: [11.4, 0, 3.3]}
  # Brick jambs either side of every window and of the door, 12 cm proud of the facade: the window
  # surrounds give the flat facade edges that fix a LiDAR along it (y).
  - {name: jambs_g_south_left, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.6], position_m: [11.94, -17.55, 1.9], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: jambs_g_south_right, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.6], position_m: [11.94, -15.45, 1.9], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: jambs_g_north_left, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.6], position_m: [11.94, 3.45, 1.9], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: jambs_g_north_right, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.6], position_m: [11.94, 5.55, 1.9], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: jambs_1_south_left, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.6], position_m: [11.94, -17.55, 5], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: jambs_1_south_right, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.6], position_m: [11.94, -15.45, 5], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: jambs_1_north_left, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.6], position_m: [11.94, 3.45, 5], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: jambs_1_north_right, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.6], position_m: [11.94, 5.55, 5], repeat: {count: 4, step_m: [0, 4, 0]}}
  - {name: jambs_1_middle_left, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.6], position_m: [11.94, -1.05, 5]}
  - {name: jambs_1_middle_right, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.6], position_m: [11.94, 1.05, 5]}
  - {name: jambs_2_left, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.4], position_m: [11.94, -17.55, 8], repeat: {count: 9, step_m: [0, 4.125, 0]}}
  - {name: jambs_2_right, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 1.4], position_m: [11.94, -15.45, 8], repeat: {count: 9, step_m: [0, 4.125, 0]}}
  - {name: jambs_door_left, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 2.4], position_m: [11.94, -1.05, 1.8]}
  - {name: jambs_door_right, component: wall, material: brick, shape: box, size_m: [0.12, 0.1, 2.4], position_m: [11.94, 1.05, 1.8]}
  # The hall's two wings come forward from both ends of the facade (a U round the forecourt): x 5 .. 12.4,
  # |y| 18 .. 26. Their inner faces (y = +-18) and the porch columns are what fix a LiDAR along the facade.
  - {name: wing_north, component: wall, material: brick, shape: box, size_m: [7.4, 8, 9], position_m: [8.7, 22, 4.5]}
  - {name: wing_south, component: wall, material: brick, shape: box, size_m: [7.4, 8, 9], position_m: [8.7, -22, 4.5]}
  # Porch columns on the landing under the canopy's ends.
  - {name: porch_columns, component: column, material: concrete, shape: box, size_m: [0.3, 0.3, 2.625], position_m: [11.0, -1.3, 1.9125], repeat: {count: 2, step_m: [0, 2.6, 0]}}
  # Street lamps along the forecourt's edge (x = 9.5) and planters between them.
  - {name: lamp_posts_south, component: other, material: painted_steel, shape: cylinder, radius_m: 0.08, height_m: 4.5, segments: 12, position_m: [9.5, -13, 2.25], repeat: {count: 2, step_m: [0, 6.5, 0]}}
  - {name: lamp_posts_north, component: other, material: painted_steel, shape: cylinder, radius_m: 0.08, height_m: 4.5, segments: 12, position_m: [9.5, 6.5, 2.25], repeat: {count: 2, step_m: [0, 6.5, 0]}}
  - {name: planters, component: other, material: concrete, shape: box, size_m: [1.0, 1.6, 0.7], position_m: [9.0, -9.75, 0.35], repeat: {count: 2, step_m: [0, 19.5, 0]}}

defects:
  # Cracks from window corners and near the door (facade face x = 12, normal -x).
  - {kind: crack, surface: facade, from_m: [12, -9.8, 2.7], to_m: [12, -9.1, 4.2], width_m: 0.02, delta_t_c: -0.9, normal: [-1, 0, 0]}
  - {kind: crack, surface: facade, from_m: [12, 6.3, 0.2], to_m: [12, 6.6, 1.1], width_m: 0.015, delta_t_c: -0.7, normal: [-1, 0, 0]}
  - {kind: crack, surface: facade, from_m: [12, 13.2, 5.8], to_m: [12, 12.6, 7.3], width_m: 0.02, delta_t_c: -0.8, normal: [-1, 0, 0]}
  - {kind: crack, surface: facade, from_m: [12, 1.1, 3.05], to_m: [12, 1.7, 4.1], width_m: 0.025, delta_t_c: -1.0, normal: [-1, 0, 0]}
  # Water-seepage stains: streaks running down from the parapet and a window sill, rising damp at the base.
  - {kind: moisture, surface: facade, from_m: [12, -14.4, 8.9], to_m: [12, -14.3, 6.2], radius_m: 0.35, edge_softness_m: 0.25, delta_t_c: -1.5, normal: [-1, 0, 0]}
  - {kind: moisture, surface: facade, from_m: [12, 10.5, 4.1], to_m: [12, 10.6, 2.9], radius_m: 0.3, edge_softness_m: 0.2, delta_t_c: -1.2, normal: [-1, 0, 0]}
  - {kind: moisture, surface: facade, centre_m: [12, -3.0, 0.4], radius_m: 0.8, edge_softness_m: 0.4, delta_t_c: -1.8, normal: [-1, 0, 0]}
  - {kind: moisture, surface: facade, centre_m: [12, 14.5, 3.6], radius_m: 0.5, edge_softness_m: 0.2, delta_t_c: -1.0, normal: [-1, 0, 0]}
  # Hollow (delaminated) render patch.
  - {kind: delamination, surface: facade, centre_m: [12, -15.0, 3.4], radius_m: 0.6, edge_softness_m: 0.2, delta_t_c: 1.0, normal: [-1, 0, 0]}
  # A puddle drying on the landing in front of the door.
  - {kind: moisture, surface: landing, centre_m: [11.2, -1.2, 0.6], radius_m: 0.3, delta_t_c: -1.0, normal: [0, 0, 1]}

shade_regions:
  # Trees south of the square (not modelled) shade its south-west corner all afternoon.
  - {name: trees_south_west, min_m: [-5, -20, -0.1], max_m: [4, -14, 3], hours: [13, 19], sun_fraction: 0.3}
