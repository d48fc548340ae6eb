# bodies_channel_2d.yaml: several solids carried by a channel flow (a short demonstration, and
# the multi-body scene of the C-vs-OpenCL bit-equality test). Three circles of 6 mm (one denser
# than the liquid, one lighter, one neutral), a fixed-velocity circle and a free ellipse in a
# 2D channel 40 mm wide, periodic along x, with gravity and a driving pressure gradient; mDBC
# walls. The liquid: rho 1000 kg/m^3, nu 1e-4 m^2/s; body force 0.5 m/s^2 gives u_max =
# f h^2 / (2 nu) ~ 1 m/s at steady state, far beyond end_time here: the flow starts up.
# The run stops at 0.2 s, before the dense circle reaches the floor: without DEM contacts
# (not implemented yet, docs/bodies.md) it would squeeze the liquid film below it until the
# health check stops the run (at t = 0.386 s, |rho/rho0 - 1| > 0.1 under the circle).
# Units SI; keys in docs/scene.md, solids in docs/bodies.md.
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
  end_time: 0.2             # s
  output_interval: 0.05     # s
  body_interval: 0.005      # s
  density_tolerance: 0.1

geometry:
  - channel: {y_min: 0.0, y_max: 0.04, layers: 3, fill: true}

solids:
  - {shape: circle, centre: [0.01, 0.02], diameter: 0.006, density: 1500.0}
  - {shape: circle, centre: [0.025, 0.012], diameter: 0.006, density: 700.0}
  - {shape: circle, centre: [0.04, 0.03], diameter: 0.006, density: 1000.0, angular_velocity: 5.0}
  - {shape: circle, centre: [0.05, 0.01], diameter: 0.006, density: 1000.0, motion: prescribed, velocity: [0.01, 0.0]}
  - {shape: ellipse, centre: [0.02, 0.032], semi_axes: [0.005, 0.0025], angle: 0.6, density: 1200.0}
