# migration_2d.yaml: inertial migration of one neutrally buoyant solid (thesis chapter 5, the
# Re = 350 case). A circle of d = 4 mm (d/D = 0.1) released at r/R = -0.5 in a 2D channel of
# D = 40 mm, periodic along x over L = 0.07 m (the thesis' pipe length), in 52 wt% glycerol-water
# (rho = 1130 kg/m^3, mu = 6.5 mPa s, nu = 5.75e-6 m^2/s) driven by a pressure gradient.
# Re = rho U D / mu = 350 with U the mean velocity 0.0503 m/s; plane Poiseuille U = f D^2 /
# (12 nu), so the body force f = 12 nu U / D^2 = 2.17e-3 m/s^2. The flow-rate drive
# (forces.mean_velocity) holds U, as the thesis' flow loop held its flow rate: under a constant
# force a d/D = 0.25 circle slows the flow by 0.2 % per second and drifts out with it
# (bench/results/migration_2d/README.md, "held flow rate"); u_max = 1.5 U = 0.075 m/s and
# c0 = 0.75 m/s is 10 u_max. The particle (1130 kg/m^3) is neutrally buoyant; gravity is off, as
# in a horizontal channel with a neutrally buoyant solid (for a denser one use
# forces.reduced_gravity, docs/bodies.md). dp = 0.5 mm: 8 particles across the solid, 80 across
# the channel (12 000 particles; 30 s of flow is ~1.8e5 steps, ~50 min on one core).
# From rest the flow would develop on the viscous time D^2 / nu = 280 s, longer than the run, so
# the channel starts from its steady profile (initial_flow: steady) and the circle at the local
# fluid velocity u(y) = f (R^2 - y^2) / (2 nu) = 0.0566 m/s at r/R = -0.5.
# The study (five release positions, resolution, density, Reynolds and size sweeps):
# bench/migration.sh and bench/migration_sweeps.sh, results in bench/results/migration_2d/.
# Particle shifting (numerics.shifting: 2, docs/physics.md) keeps the base flow steady: without
# it the flow rate drifts down after ~3 s, to 0.90 of Poiseuille's by 30 s, as the particle
# lattice breaks down next to the mDBC walls; with it Q/Q_ref stays within 0.998-1.002 for 30 s
# (bench/results/migration_2d/README.md, "The base flow"; bench/base_flow.sh measures it).
# The trajectory is written to RUN/bodies.csv every run.body_interval; then
#   build/sluice analyze trajectory RUN --from 20
name: migration_2d_p025
dimensions: 2

domain:
  min: [0.0, -0.0222]       # m; room for 3 wall layers below y = -0.02 down to dp = 0.7 mm
  max: [0.07, 0.0222]
  periodic: [true, false]

fluid:
  density: 1130.0           # kg/m^3
  viscosity: 5.75e-6        # m^2/s
  sound_speed: 0.75

forces:
  body_force: [2.17e-3, 0.0]
  mean_velocity: 0.0503125

numerics:
  dp: 0.0005
  viscosity: laminar
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2
  precision: float32
  shifting: 2

run:
  end_time: 25
  output_interval: 1.0      # s
  body_interval: 0.05

geometry:
  - channel: {y_min: -0.02, y_max: 0.02, layers: 3, fill: true, initial_flow: steady}

solids:
  - {shape: circle, diameter: 0.004, centre: [0.01, 0.005], density: 1130.0, velocity: [0.0707609, 0.0]}
