# Pedestrian overpass over a road, after the Thermo-LIO paper's first site (Suzhou, summer).
# Geometry: /work/helpers/GEOMETRY.md; format: sim/scenes/README.md. World: x east, y north, z up, metres.
name: overpass
location:
  latitude_deg: 31.3
  longitude_deg: 120.7
  day_of_year: 200
  utc_offset_h: 8          # China Standard Time
  world_x_bearing_deg: 90  # the road runs east-west along x
ambient_temperature_c: [[5, 26.0], [9, 28.5], [14.5, 33.0], [18, 31.5], [22, 28.5]]
sky_temperature_c: [[5, 14.0], [14, 19.0], [22, 16.0]]   # humid summer sky, clear

materials:
  concrete:
    emissivity: 0.94
    reflectivity: 0.35
    temperature_c: [[5.5, 26.8], [9, 28.0], [15, 32.5], [19, 32.0], [23, 29.3]]
    sun_response_c: 16
  asphalt:
    emissivity: 0.95
    reflectivity: 0.12
    temperature_c: [[5.5, 27.5], [9, 29.5], [14.5, 36.0], [19, 34.0], [23, 31.0]]
    sun_response_c: 22
  paving:
    emissivity: 0.93
    reflectivity: 0.30
    temperature_c: [[5.5, 26.5], [15, 33.0], [23, 29.0]]
    sun_response_c: 16
  grass:
    emissivity: 0.97
    reflectivity: 0.45
    temperature_c: [[5, 24.5], [14, 31.0], [22, 26.5]]
    sun_response_c: 6
  galvanised_steel:        # posts: mostly reflection, its apparent temperature is not its own
    emissivity: 0.25
    reflectivity: 0.55
    specular: true
    temperature_c: [[5, 25.5], [14.5, 33.5], [22, 28.0]]
    sun_response_c: 18
  painted_steel:
    emissivity: 0.90
    reflectivity: 0.30
    temperature_c: [[5, 25.5], [14.5, 33.5], [22, 28.0]]
    sun_response_c: 18
  foliage:                 # transpiration keeps leaves near the air temperature
    emissivity: 0.97
    reflectivity: 0.45
    temperature_c: [[5, 25.5], [14.5, 31.5], [22, 27.5]]
    sun_response_c: 3
  bark:
    emissivity: 0.95
    reflectivity: 0.30
    temperature_c: [[5, 26.0], [14.5, 32.0], [22, 28.0]]
    sun_response_c: 8

surfaces:
  # Ground: asphalt road |y| <= 6, pavements 6..8, grass 8..20.
  - {name: road, component: ground, material: asphalt, shape: plane, size_m: [80, 12], position_m: [0, 0, 0]}
  - {name: pavement_south, component: ground, material: paving, shape: plane, size_m: [80, 2], position_m: [0, -7, 0]}
  - {name: pavement_north, component: ground, material: paving, shape: plane, size_m: [80, 2], position_m: [0, 7, 0]}
  - {name: grass_south, component: ground, material: grass, shape: plane, size_m: [80, 12], position_m: [0, -14, 0]}
  - {name: grass_north, component: ground, material: grass, shape: plane, size_m: [80, 12], position_m: [0, 14, 0]}

  # Deck x in [-1.5, 1.5], y in [-14, 14], underside z = 5.0, top z = 5.6; piers at y = -7.5 and +7.5.
  - {name: deck, component: deck, material: concrete, shape: box, size_m: [3.0, 28.0, 0.6], position_m: [0, 0, 5.3]}
  - {name: pier_south, component: column, material: concrete, shape: box, size_m: [2.4, 0.8, 5.0], position_m: [0, -7.5, 2.5]}
  - {name: pier_north, component: column, material: concrete, shape: box, size_m: [2.4, 0.8, 5.0], position_m: [0, 7.5, 2.5]}
  # Stair slabs from the deck ends (|y| = 14, z = 5.6) down to the ground at |y| = 22 (35 deg).
  - name: stair_north
    component: stair
    material: concrete
    shape: box
    size_m: [3.0, 9.77, 0.3]
    position_m: [0, 17.914, 2.677]
    rotation_deg: [-35.0, 0, 0]
  - name: stair_south
    component: stair
    material: concrete
    shape: box
    size_m: [3.0, 9.77, 0.3]
    position_m: [0, -17.914, 2.677]
    rotation_deg: [35.0, 0, 0]

  # Railing along both deck edges, 1.1 m high: galvanised posts every 2 m (mesh), painted rails.
  - name: posts_east
    component: railing
    material: galvanised_steel
    shape: mesh
    file: meshes/railing_post.ply
    position_m: [1.44, -14, 5.6]
    repeat: {count: 15, step_m: [0, 2, 0]}
  - name: posts_west
    component: railing
    material: galvanised_steel
    shape: mesh
    file: meshes/railing_post.ply
    position_m: [-1.44, -14, 5.6]
    repeat: {count: 15, step_m: [0, 2, 0]}
  - name: top_rail_east
    component: railing
    material: painted_steel
    shape: cylinder
    radius_m: 0.025
    height_m: 28.0
    segments: 12
    position_m: [1.44, 0, 6.7]
    rotation_deg: [90, 0, 0]   # axis along y
  - name: top_rail_west
    component: railing
    material: painted_steel
    shape: cylinder
    radius_m: 0.025
    height_m: 28.0
    segments: 12
    position_m: [-1.44, 0, 6.7]
    rotation_deg: [90, 0, 0]
  - name: mid_rails
    component: railing
    material: painted_steel
    shape: cylinder
    radius_m: 0.015
    height_m: 28.0
    segments: 8
    position_m: [-1.44, 0, 6.15]
    rotation_deg: [90, 0, 0]
    repeat: {count: 2, step_m: [2.88, 0, 0]}

  # Trees on the south (y < 0) side beside the deck: their crowns shade the south half in the morning.
  - name: trunks_east
    component: other
    material: bark
    shape: cylinder
    radius_m: 0.18
    height_m: 4.6
    segments: 10
    position_m: [3.8, -8.5, 2.3]
    repeat: {count: 3, step_m: [0, -2.8, 0]}
  - name: trunks_west
    component: other
    material: bark
    shape: cylinder
    radius_m: 0.18
    height_m: 4.6
    segments: 10
    position_m: [-3.8, -8.5, 2.3]
    repeat: {count: 3, step_m: [0, -2.8, 0]}
  - name: crowns_east
    component: other
    material: foliage
    shape: mesh
    file: meshes/tree_crown.obj
    scale: 2.2
    position_m: [3.8, -8.5, 6.6]
    repeat: {count: 3, step_m: [0, -2.8, 0]}
  - name: crowns_west
    component: other
    material: foliage
    shape: mesh
    file: meshes/tree_crown.obj
    scale: 2.2
    position_m: [-3.8, -8.5, 6.6]
    repeat: {count: 3, step_m: [0, -2.8, 0]}

defects:
  # Corroded, wet underside (z = 5.0 face) seen from the road.
  - {kind: moisture, surface: deck, centre_m: [0.3, 3.0, 5.0], radius_m: 0.6, edge_softness_m: 0.25, delta_t_c: -1.8, normal: [0, 0, -1]}
  - {kind: moisture, surface: deck, centre_m: [-0.6, -4.2, 5.0], radius_m: 0.45, edge_softness_m: 0.2, delta_t_c: -1.2, normal: [0, 0, -1]}
  # Leaking joint above the north pier: a wet band across the underside.
  - {kind: moisture, surface: deck, from_m: [-1.2, 6.6, 5.0], to_m: [1.2, 6.6, 5.0], radius_m: 0.25, edge_softness_m: 0.15, delta_t_c: -1.0, normal: [0, 0, -1]}
  - {kind: delamination, surface: deck, centre_m: [0.5, -1.5, 5.0], radius_m: 0.5, edge_softness_m: 0.2, delta_t_c: 1.2, normal: [0, 0, -1]}
  - {kind: delamination, surface: deck, centre_m: [-0.4, 10.5, 5.0], radius_m: 0.7, edge_softness_m: 0.3, delta_t_c: 0.8, normal: [0, 0, -1]}
  # Pier faces towards the road.
  - {kind: moisture, surface: pier_south, centre_m: [0.3, -7.1, 1.2], radius_m: 0.5, edge_softness_m: 0.2, delta_t_c: -2.0, normal: [0, 1, 0]}
  - {kind: delamination, surface: pier_north, centre_m: [-0.5, 7.1, 3.0], radius_m: 0.4, edge_softness_m: 0.15, delta_t_c: 1.0, normal: [0, -1, 0]}
  # Cracks on the deck side faces (x = +-1.5, z 5.0 .. 5.6).
  - {kind: crack, surface: deck, from_m: [1.5, -2.0, 5.05], to_m: [1.5, -1.7, 5.55], width_m: 0.02, delta_t_c: -0.8, normal: [1, 0, 0]}
  - {kind: crack, surface: deck, from_m: [1.5, 4.0, 5.02], to_m: [1.5, 4.5, 5.45], width_m: 0.02, delta_t_c: -0.7, normal: [1, 0, 0]}
  - {kind: crack, surface: deck, from_m: [-1.5, 1.0, 5.1], to_m: [-1.5, 1.9, 5.5], width_m: 0.025, delta_t_c: -0.9, normal: [-1, 0, 0]}
  - {kind: crack, surface: deck, from_m: [-1.5, -9.0, 5.02], to_m: [-1.5, -8.8, 5.58], width_m: 0.02, delta_t_c: -0.6, normal: [-1, 0, 0]}

shade_regions:
  # Dappled shade of the tree row over the whole south half of the deck in the morning (the crowns above
  # shade parts of it by ray casting too).
  - {name: tree_row_morning, min_m: [-1.6, -14.1, 4.9], max_m: [1.6, 0.0, 5.7], hours: [5, 12.5], sun_fraction: 0.25, fade_h: 1.0}
