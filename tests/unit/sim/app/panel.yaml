# A test scene for the edge integration: the wall of wall.yaml at 30 C and, 2 m in front of it, a warmer
# (40 C) 6 x 6 m panel whose top edge (z = 3) crosses the camera's upper field. Black bodies, no sun.
name: panel
location: {latitude_deg: 31.3, longitude_deg: 120.7, day_of_year: 200, utc_offset_h: 8}
ambient_temperature_c: 30.0
sky_temperature_c: 30.0
materials:
  brick: {emissivity: 1.0, reflectivity: 0.5, temperature_c: 30.0, sun_response_c: 0}
  heater: {emissivity: 1.0, reflectivity: 0.5, temperature_c: 40.0, sun_response_c: 0}
surfaces:
  - {name: wall, material: brick, shape: plane, size_m: [40, 40], position_m: [10, 0, 2], rotation_deg: [0, -90, 0]}
  - {name: panel, material: heater, shape: plane, size_m: [6, 6], position_m: [8, 0, 0], rotation_deg: [0, -90, 0]}
