# A road culvert's outlet headwall in a grass embankment (Suzhou, summer afternoon), for benchmarking the
# LIO's degeneracy detection on a structure the overpass and the facades are not: one wide concrete wall
# with two splayed, stepped wing walls, a concrete pipe sticking out of it and a parapet on top, a
# concrete apron and a gravel channel in front. Defects: a wet stain below the pipe, a leaking coping joint,
# a delamination on the headwall and a crack in each wing wall.
# Format: sim/scenes/README.md. World: x east, y north, z up, metres, ground z = 0. The headwall's face is
# x = 10, y -4.5 .. 4.5, facing -x (west: afternoon sun); the pipe and the channel run along x at y = 0.
name: culvert
location:
  latitude_deg: 31.3
  longitude_deg: 120.7
  day_of_year: 200
  utc_offset_h: 8          # China Standard Time
  world_x_bearing_deg: 90  # x east, y north
ambient_temperature_c: [[5, 26.0], [9, 28.5], [14.5, 33.0], [18, 31.5], [22, 28.5]]
sky_temperature_c: [[5, 14.0], [14, 19.0], [22, 16.0]]

materials:
  concrete:                # headwall, parapet, wing walls: massive, lags the air
    emissivity: 0.94
    reflectivity: 0.35
    temperature_c: [[5.5, 26.8], [9, 28.0], [15, 32.5], [19, 32.0], [23, 29.3]]
    sun_response_c: 16
  wet_concrete:            # the apron the outlet runs over: evaporation keeps it cooler, darker for the laser
    emissivity: 0.96
    reflectivity: 0.22
    temperature_c: [[5.5, 25.5], [9, 26.3], [15, 29.0], [19, 28.8], [23, 27.0]]
    sun_response_c: 8
  pipe_concrete:           # the precast pipe: thinner than the wall, follows the air more closely
    emissivity: 0.94
    reflectivity: 0.33
    temperature_c: [[5.5, 26.0], [9, 28.0], [14.5, 33.5], [19, 31.5], [23, 28.5]]
    sun_response_c: 14
  pipe_bore:               # the dark, damp inside of the pipe a little way in (water and shade)
    emissivity: 0.96
    reflectivity: 0.10
    temperature_c: [[5.5, 25.0], [14.5, 27.0], [23, 26.0]]
    sun_response_c: 0
  gravel:                  # the channel bed below the apron
    emissivity: 0.93
    reflectivity: 0.28
    temperature_c: [[5.5, 25.8], [15, 31.0], [23, 27.8]]
    sun_response_c: 14
  grass:
    emissivity: 0.97
    reflectivity: 0.45
    temperature_c: [[5, 24.5], [14, 31.0], [22, 26.5]]
    sun_response_c: 6

surfaces:
  # Ground: a gravel channel |y| <= 1.5 running west from the apron, grass either side up to the
  # embankment; the walker's side is x < 5.25 (the toe of the embankment slopes).
  - {name: channel, component: ground, material: gravel, shape: plane, size_m: [26.5, 3], position_m: [-6.75, 0, 0]}
  - {name: grass_south, component: ground, material: grass, shape: plane, size_m: [30.5, 28.5], position_m: [-4.75, -15.75, 0]}
  - {name: grass_north, component: ground, material: grass, shape: plane, size_m: [30.5, 28.5], position_m: [-4.75, 15.75, 0]}
  # Apron slab between the wing walls, x 6.5 .. 10, |y| <= 4.5, top 5 cm above the ground.
  - {name: apron, component: ground, material: wet_concrete, shape: box, size_m: [3.5, 9, 0.15], position_m: [8.25, 0, -0.025]}

  # Headwall 0.5 m thick: face x = 10, y -4.5 .. 4.5, z 0 .. 3.5. On top a parapet 0.25 m thick set back
  # 0.1 m (face x = 10.1, z 3.5 .. 4.3) under a coping 0.4 m wide (x 10.025 .. 10.425, z 4.3 .. 4.42).
  - {name: headwall, component: wall, material: concrete, shape: box, size_m: [0.5, 9, 3.5], position_m: [10.25, 0, 1.75]}
  - {name: parapet, component: wall, material: concrete, shape: box, size_m: [0.25, 9, 0.8], position_m: [10.225, 0, 3.9]}
  - {name: coping, component: wall, material: concrete, shape: box, size_m: [0.4, 9.2, 0.12], position_m: [10.225, 0, 4.36]}

  # Wing walls 0.4 m thick from the headwall's ends, splayed 45 deg towards -x (the north one along
  # (-0.707, 0.707), the south one along (-0.707, -0.707)): their faces towards the channel start at
  # (10, +-4.5) and end 4.5 m out at (6.82, +-7.68). Three steps 1.6 m long (the first reaches 0.3 m into
  # the headwall) with tops at z 3.5, 2.6 and 1.7: each copy is the same 3.5 m box moved 1.6 m out and
  # 0.9 m down, its foot below the ground.
  - name: wing_north
    component: wall
    material: concrete
    shape: box
    size_m: [1.6, 0.4, 3.5]
    position_m: [9.7879, 4.9950, 1.75]
    rotation_deg: [0, 0, 135]
    repeat: {count: 3, step_m: [-1.13137, 1.13137, -0.9]}
  - name: wing_south
    component: wall
    material: concrete
    shape: box
    size_m: [1.6, 0.4, 3.5]
    position_m: [9.7879, -4.9950, 1.75]
    rotation_deg: [0, 0, -135]
    repeat: {count: 3, step_m: [-1.13137, -1.13137, -0.9]}

  # Outlet pipe, 1.2 m outside diameter, axis along x at y = 0, z = 1.1 (its invert 0.5 m above the
  # apron): from x = 9.5 (0.5 m proud of the headwall) into the wall, open at the mouth; 0.3 m in, the dark
  # bore (a disc of radius 0.5) closes the view.
  - name: pipe
    component: other
    material: pipe_concrete
    shape: cylinder
    radius_m: 0.6
    height_m: 0.9
    segments: 48
    caps: false
    position_m: [9.95, 0, 1.1]
    rotation_deg: [0, 90, 0]   # axis along x
  - name: pipe_bore
    component: other
    material: pipe_bore
    shape: cylinder
    radius_m: 0.5
    height_m: 0.3
    segments: 48
    position_m: [9.95, 0, 1.1]
    rotation_deg: [0, 90, 0]

  # The road embankment the culvert runs under: fill behind the headwall (x 10.5 .. 20, top z = 3.5) and,
  # beyond the wing walls' ends (|y| >= 7.97), its grass side slopes (1 : 1.5) from the top at x = 10.5
  # down to the toe at x = 5.25.
  - {name: embankment_fill, component: ground, material: grass, shape: box, size_m: [9.5, 60, 3.5], position_m: [15.25, 0, 1.75]}
  - {name: slope_north, component: ground, material: grass, shape: plane, size_m: [6.3097, 22.03], position_m: [7.875, 18.985, 1.75], rotation_deg: [0, -33.690, 0]}
  - {name: slope_south, component: ground, material: grass, shape: plane, size_m: [6.3097, 22.03], position_m: [7.875, -18.985, 1.75], rotation_deg: [0, -33.690, 0]}

defects:
  # Water seeping round the pipe: a wet stain running down the headwall from below the pipe to the apron.
  - {kind: moisture, surface: headwall, from_m: [10, 0.15, 0.48], to_m: [10, 0.25, 0.1], radius_m: 0.3, edge_softness_m: 0.15, delta_t_c: -2.0, normal: [-1, 0, 0]}
  # A leaking joint under the parapet: a streak down the headwall's south half.
  - {kind: moisture, surface: headwall, from_m: [10, -3.2, 3.4], to_m: [10, -3.1, 2.3], radius_m: 0.25, edge_softness_m: 0.15, delta_t_c: -1.3, normal: [-1, 0, 0]}
  # Hollow concrete over corroded bars on the headwall's north half.
  - {kind: delamination, surface: headwall, centre_m: [10, 2.9, 2.2], radius_m: 0.5, edge_softness_m: 0.2, delta_t_c: 1.2, normal: [-1, 0, 0]}
  # A diagonal crack in the north wing's middle step (its face towards the channel, normal (-0.707, -0.707)).
  - {kind: crack, surface: wing_north, from_m: [8.798, 5.702, 2.45], to_m: [8.409, 6.091, 1.1], width_m: 0.025, delta_t_c: -0.9, normal: [-0.707, -0.707, 0]}
  # A near-vertical crack in the south wing's last step (normal (-0.707, 0.707)).
  - {kind: crack, surface: wing_south, from_m: [7.737, -6.763, 1.6], to_m: [7.454, -7.046, 0.4], width_m: 0.02, delta_t_c: -0.8, normal: [-0.707, 0.707, 0]}
