# An apartment block's west facade in the evening: rendered external insulation over a concrete frame, with
# balconies on the first floor and short end walls forward at both ends. Its defects are the ones the hall and
# the overpass do not have: thermal bridges (a floor slab's edge, lintels over the ground-floor windows, a
# column), warm at night as the heat flows out through them, beside rising damp, a crack and a wet balcony
# underside. Format: sim/scenes/README.md. World: x east, y north, z up, metres; the facade is x = 12,
# facing -x (west).
name: residential
location:
  latitude_deg: 48.1
  longitude_deg: 11.6
  day_of_year: 290
  utc_offset_h: 8          # the simulator's sites share one offset (deploy/config/sim.yaml session.utc_offset_h)
  world_x_bearing_deg: 90
ambient_temperature_c: [[5, 8.0], [14, 16.0], [22, 11.0]]
sky_temperature_c: [[5, -8.0], [14, -2.0], [22, -6.0]]

materials:
  render:                  # mineral render over insulation: its surface follows the air
    emissivity: 0.93
    reflectivity: 0.45
    temperature_c: [[5, 7.5], [14, 15.0], [19, 13.0], [23, 10.0]]
    sun_response_c: 10
  concrete:
    emissivity: 0.94
    reflectivity: 0.35
    temperature_c: [[5, 8.0], [14, 14.5], [19, 13.5], [23, 10.5]]
    sun_response_c: 14
  glass:
    emissivity: 0.90
    reflectivity: 0.06
    specular: true
    temperature_c: [[5, 10.0], [14, 16.0], [22, 13.0]]
    sun_response_c: 4
  paving:
    emissivity: 0.92
    reflectivity: 0.30
    temperature_c: [[5, 6.5], [14, 15.0], [23, 9.0]]
    sun_response_c: 14
  painted_steel:
    emissivity: 0.90
    reflectivity: 0.40
    temperature_c: [[5, 6.0], [14, 15.0], [22, 9.5]]
    sun_response_c: 10

surfaces:
  - {name: ground, material: paving, shape: plane, size_m: [17, 34], position_m: [3.5, 0, 0], component: ground}
  # The facade: x = 12, y in [-15, 15], z in [0, 9.3].
  - {name: facade, material: render, shape: box, size_m: [0.4, 30, 9.3], position_m: [12.2, 0, 4.65], component: wall}
  # Short end walls forward of the facade (x 6 .. 12.4): what fixes a LiDAR along it, with the balconies.
  - {name: end_north, material: render, shape: box, size_m: [6.4, 0.4, 9.3], position_m: [9.2, 15.2, 4.65], component: wall}
  - {name: end_south, material: render, shape: box, size_m: [6.4, 0.4, 9.3], position_m: [9.2, -15.2, 4.65], component: wall}
  # First-floor balconies: concrete slabs 1.2 m deep, 3 m wide, 0.2 m thick, underside at z = 3.0.
  - {name: balconies, material: concrete, shape: box, size_m: [1.2, 3.0, 0.2], position_m: [11.4, -9, 3.1], repeat: {count: 4, step_m: [0, 6, 0]}, component: deck}
  # Glass doors onto the balconies (1.0 m wide, 2.2 m tall) and ground-floor windows (1.4 m square), 1 cm
  # in front of the render. A plane's normal is local +z; pitch -90 turns it to -x, size_m then [height, width].
  - {name: balcony_doors, material: glass, shape: plane, size_m: [2.2, 1.0], position_m: [11.99, -9, 4.35], rotation_deg: [0, -90, 0], repeat: {count: 4, step_m: [0, 6, 0]}, component: window}
  - {name: windows_ground, material: glass, shape: plane, size_m: [1.4, 1.4], position_m: [11.99, -6, 1.5], rotation_deg: [0, -90, 0], repeat: {count: 3, step_m: [0, 6, 0]}, component: window}
  - {name: windows_second, material: glass, shape: plane, size_m: [1.4, 1.4], position_m: [11.99, -9, 7.4], rotation_deg: [0, -90, 0], repeat: {count: 4, step_m: [0, 6, 0]}, component: window}
  # Window sills 8 cm proud under every window: more edges along the facade.
  - {name: sills_ground, material: concrete, shape: box, size_m: [0.08, 1.6, 0.06], position_m: [11.96, -6, 0.77], repeat: {count: 3, step_m: [0, 6, 0]}, component: wall}
  - {name: sills_second, material: concrete, shape: box, size_m: [0.08, 1.6, 0.06], position_m: [11.96, -9, 6.67], repeat: {count: 4, step_m: [0, 6, 0]}, component: wall}
  # Pilasters 20 cm proud of the render, between the bays: vertical edges along the facade for the LiDAR (a flat
  # rendered facade with only the balconies let the LIO slip along it by 15 %).
  - {name: pilasters, material: render, shape: box, size_m: [0.2, 0.4, 9.3], position_m: [11.9, -13.5, 4.65], repeat: {count: 10, step_m: [0, 3, 0]}, component: wall}
  - {name: downpipes, material: painted_steel, shape: cylinder, radius_m: 0.05, height_m: 9.0, segments: 10, position_m: [11.9, -14.6, 4.5], repeat: {count: 2, step_m: [0, 29.2, 0]}, component: other}
  - {name: bollards, material: concrete, shape: cylinder, radius_m: 0.12, height_m: 0.9, segments: 12, position_m: [7.0, -10.5, 0.45], repeat: {count: 4, step_m: [0, 7, 0]}, component: other}

defects:
  # Thermal bridges, warm at night: the second floor slab's edge behind the render (a band along the whole
  # facade), the lintels over the ground-floor windows, a column through the insulation.
  - {kind: thermal_bridge, surface: facade, from_m: [12, -13.0, 6.05], to_m: [12, 13.0, 6.05], radius_m: 0.12, edge_softness_m: 0.12, delta_t_c: 1.4, normal: [-1, 0, 0]}
  - {kind: thermal_bridge, surface: facade, from_m: [12, -6.9, 2.45], to_m: [12, -5.1, 2.45], radius_m: 0.1, edge_softness_m: 0.1, delta_t_c: 1.1, normal: [-1, 0, 0]}
  - {kind: thermal_bridge, surface: facade, from_m: [12, -0.9, 2.45], to_m: [12, 0.9, 2.45], radius_m: 0.1, edge_softness_m: 0.1, delta_t_c: 1.0, normal: [-1, 0, 0]}
  - {kind: thermal_bridge, surface: facade, from_m: [12, 5.1, 2.45], to_m: [12, 6.9, 2.45], radius_m: 0.1, edge_softness_m: 0.1, delta_t_c: 0.9, normal: [-1, 0, 0]}
  - {kind: thermal_bridge, surface: facade, from_m: [12, -12.0, 0.3], to_m: [12, -12.0, 5.6], radius_m: 0.15, edge_softness_m: 0.12, delta_t_c: 0.9, normal: [-1, 0, 0]}
  # Rising damp at the foot of the facade, a crack from a window corner, a wet balcony underside.
  - {kind: moisture, surface: facade, centre_m: [12, 3.0, 0.5], radius_m: 0.6, edge_softness_m: 0.3, delta_t_c: -1.3, normal: [-1, 0, 0]}
  - {kind: crack, surface: facade, from_m: [12, 0.75, 2.3], to_m: [12, 1.15, 3.4], width_m: 0.02, delta_t_c: -0.8, normal: [-1, 0, 0]}
  - {kind: moisture, surface: balconies, centre_m: [11.3, 3.0, 3.0], radius_m: 0.45, edge_softness_m: 0.2, delta_t_c: -1.2, normal: [0, 0, -1]}
