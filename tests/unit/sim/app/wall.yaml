# A test scene: one brick wall at x = 10 facing -x, at a constant 30 C, with two wet (colder) patches.
name: wall
location: {latitude_deg: 31.3, longitude_deg: 120.7, day_of_year: 200, utc_offset_h: 8}
ambient_temperature_c: 30.0
sky_temperature_c: 30.0
materials:
  brick: {emissivity: 1.0, reflectivity: 0.5, temperature_c: 30.0, sun_response_c: 0}
surfaces:
  - {name: wall, material: brick, shape: plane, size_m: [40, 40], position_m: [10, 0, 2], rotation_deg: [0, -90, 0]}
defects:
  - {kind: moisture, surface: wall, centre_m: [10, 1.5, 2.5], radius_m: 0.4, edge_softness_m: 0.05, delta_t_c: -1.0, normal: [-1, 0, 0]}
  - {kind: moisture, surface: wall, centre_m: [10, -2.0, 1.0], radius_m: 0.4, edge_softness_m: 0.05, delta_t_c: -2.0, normal: [-1, 0, 0]}
