# dense_channel_2d.yaml: a dense suspension, 40 % of the area in solids, settling into a packed
# bed in a channel flow (a stiff hard case for the DEM contacts, thesis 3.5-3.6;
# docs/bodies.md). 2D channel D = 40 mm, periodic along x over 0.07 m (the geometry of
# cases/migration_2d.yaml), 52 wt% glycerol-water (rho 1130 kg/m^3, nu 5.75e-6 m^2/s) driven by
# f = 2.17e-3 m/s^2, with gravity; 89 circles of d = 4 mm and 1500 kg/m^3 (density ratio 1.33)
# placed at random (seed 7, gaps >= dp) fill 40 % of the channel and settle onto the floor,
# where many of them touch at once. Contacts between the circles and with the walls: Hertz,
# E = 1e8 Pa (a soft solid keeps the DEM step near the SPH one), e = 0.5, mu = 0.3.
# c0 = 6 m/s: 10 x sqrt(g D), so the hydrostatic column compresses by ~1 %. dp = 0.4 mm (10
# particles across a circle, ~18 500 particles).
name: dense_channel_2d
dimensions: 2

domain:
  min: [0.0, -0.0222]       # m; 3 wall layers of 0.4 mm below y = -0.02
  max: [0.07, 0.0222]
  periodic: [true, false]

fluid:
  density: 1130.0           # kg/m^3
  viscosity: 5.75e-6        # m^2/s
  sound_speed: 6.0          # m/s

forces:
  gravity: [0.0, -9.81]        # m/s^2
  body_force: [2.17e-3, 0.0]   # m/s^2

numerics:
  dp: 0.0004                # m
  viscosity: laminar
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 2.0             # s
  output_interval: 0.1      # s
  body_interval: 0.01       # s

geometry:
  - channel: {y_min: -0.02, y_max: 0.02, layers: 3, fill: true}

contacts:
  model: hertz
  solids: {young_modulus: 1.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}
  walls:  {young_modulus: 1.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}

solids:
  - {shape: circle, diameter: 0.004, density: 1500.0, volume_fraction: 0.4, seed: 7,
     region: {min: [0.0, -0.02], max: [0.07, 0.02]}}
