# bodies_channel_2d.yaml: several solids carried by a channel flow, colliding with each other
# and with the walls (a short demonstration, and the multi-body scene of the C-vs-OpenCL
# bit-equality test). Three circles of 6 mm (one denser than the liquid, one lighter, one
# neutral), a fixed-velocity circle, a free ellipse, two 4 mm circles launched at each other
# 0.1 mm apart (they touch at 3.3 ms, step 57, and stay pressed together by the liquid) and a
# dense 4 mm circle that touches the floor at the start, in a 2D channel 40 mm wide, periodic
# along x, with gravity and a driving pressure gradient; mDBC walls. The liquid: rho 1000
# kg/m^3, nu 1e-4 m^2/s; body force 0.5 m/s^2 gives u_max = f h^2 / (2 nu) ~ 1 m/s at steady
# state, far beyond end_time here: the flow starts up.
# DEM contacts (Hertz, E = 1e8 Pa, e = 0.5, mu = 0.3): the dense 6 mm circle (density ratio
# 1.5) lands on the floor at t ~ 0.39 s and stays there (without contacts it squeezed the
# liquid film below it until the health check stopped the run).
# Units SI; keys in docs/scene.md, solids and contacts in docs/bodies.md.
name: bodies_channel_2d
dimensions: 2

domain:
  min: [0.0, -0.005]
  max: [0.06, 0.045]
  periodic: [true, false]

fluid:
  density: 1000.0           # kg/m^3
  viscosity: 1.0e-4         # m^2/s
  sound_speed: 4.0          # m/s

forces:
  gravity: [0.0, -9.81]     # m/s^2
  body_force: [0.5, 0.0]    # m/s^2

numerics:
  dp: 0.001                 # m
  viscosity: laminar
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 0.6             # s
  output_interval: 0.05     # s
  body_interval: 0.005      # s
  density_tolerance: 0.1

geometry:
  - channel: {y_min: 0.0, y_max: 0.04, layers: 3, fill: true}

contacts:
  model: hertz
  solids: {young_modulus: 1.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}
  walls:  {young_modulus: 1.0e8, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}

solids:
  - {shape: circle, centre: [0.01, 0.02], diameter: 0.006, density: 1500.0}
  - {shape: circle, centre: [0.025, 0.012], diameter: 0.006, density: 700.0}
  - {shape: circle, centre: [0.04, 0.03], diameter: 0.006, density: 1000.0, angular_velocity: 5.0}
  - {shape: circle, centre: [0.05, 0.01], diameter: 0.006, density: 1000.0, motion: prescribed, velocity: [0.01, 0.0]}
  - {shape: ellipse, centre: [0.02, 0.032], semi_axes: [0.005, 0.0025], angle: 0.6, density: 1200.0}
  - {shape: circle, centre: [0.0335, 0.02], diameter: 0.004, density: 1000.0, velocity: [0.15, 0.0]}
  - {shape: circle, centre: [0.0376, 0.02], diameter: 0.004, density: 1000.0, velocity: [-0.15, 0.0]}
  - {shape: circle, centre: [0.003, 0.002], diameter: 0.004, density: 1500.0}
