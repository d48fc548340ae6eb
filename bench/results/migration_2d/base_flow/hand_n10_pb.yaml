# migration_2d.yaml: inertial migration of one neutrally buoyant solid (thesis chapter 5, the
# Re = 350 case). A circle of d = 4 mm (d/D = 0.1) released at r/R = -0.5 in a 2D channel of
# D = 40 mm, periodic along x over L = 0.07 m (the thesis' pipe length), in 52 wt% glycerol-water
# (rho = 1130 kg/m^3, mu = 6.5 mPa s, nu = 5.75e-6 m^2/s) driven by a pressure gradient.
# Re = rho U D / mu = 350 with U the mean velocity 0.0503 m/s; plane Poiseuille U = f D^2 /
# (12 nu), so the body force f = 12 nu U / D^2 = 2.17e-3 m/s^2; u_max = 1.5 U = 0.075 m/s and
# c0 = 1.5 m/s is 20 u_max. The particle (1130 kg/m^3) is neutrally buoyant; gravity is off, as
# in a horizontal channel with a neutrally buoyant solid. dp = 0.4 mm: 10 particles across the
# solid, 100 across the channel (18 200 particles). Release the other positions of the thesis
# with --set, e.g. (r/R = 0.25): --set 'solids[0]...' is not an override path, so copy the file
# and change centre[1] (y = r/R * 0.02 m). The run is long (30 s of flow, ~4e5 steps): the
# trajectory is written to RUN/bodies.csv every run.body_interval.
# Status: runs; the equilibrium position has not yet been validated (docs/bodies.md). From rest
# the flow develops on the viscous time D^2 / nu = 280 s: measured at dp = 0.7 mm, the
# centreline speed is 12 % of u_max after 4.3 s and the circle has moved 0.0005 R. So 30 s
# from rest (the thesis' run length) is still the start-up; a migration study needs the flow
# started from its steady profile: add `initial_flow: steady` to the channel (and give the
# circle the local fluid velocity, e.g. velocity: [0.0566, 0.0] at r/R = -0.5).
name: n10_pb
dimensions: 2

domain:
  min: [0.0, -0.0232]       # m; 3 wall layers of 0.4 mm below y = -0.02
  max: [0.07, 0.0232]
  periodic: [true, false]

fluid:
  density: 1130.0           # kg/m^3
  viscosity: 5.75e-6        # m^2/s
  sound_speed: 0.75

forces:
  body_force: [2.17e-3, 0.0]   # m/s^2

numerics:
  dp: 0.001
  viscosity: laminar
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 15
  output_interval: 1.0      # s
  body_interval: 0.05

geometry:
  - channel: {y_min: -0.02, y_max: 0.02, layers: 3, fill: true, initial_flow: steady}

