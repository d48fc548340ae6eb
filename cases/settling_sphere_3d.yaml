# settling_sphere_3d.yaml: a sphere settling at particle Re << 1 (validation.md 8a; thesis 3.6;
# docs/bodies.md). A sphere of d = 20 mm and 1500 kg/m^3 in a fully periodic cube of side
# L = 50 mm of a viscous liquid (rho 1000 kg/m^3, nu 0.01 m^2/s, mu = 10 Pa s): the periodic
# images make it a simple cubic array (volume fraction c = 0.0335), whose settling speed has a
# closed form (Hasimoto 1959; Sangani & Acrivos 1982), the Stokes drag 6 pi mu a U times
# K = 1 / (1 - 1.7601 c^1/3 + c - 1.5593 c^2 + ...) = 2.152 (with (1 - c) for a force on the
# liquid alone: docs/bodies.md). Gravity g = 1 m/s^2 along -x, and a driving pressure gradient
# (body force along +x, 1.0168 g) carries the weight of the liquid and of the sphere, so the
# total momentum stays zero and the sphere falls through the liquid at a steady speed, ~5.4e-4 m/s,
# Re = U a / nu ~ 5e-4, reached after ~0.1 s (the periodic cell's viscous time).
# Measured at dp = 2.5 mm (8 particles across, 8000 particles, ~50 s on 2 cores): the relative
# speed is 3.8 % above the drag law (3.4 % at dp = 1.667 mm, 12 across: --set
# numerics.dp=0.0016666666666666668). The lattice sphere's volume differs a little from the
# analytic one, so the body force above leaves a tiny net force: liquid and sphere then drift
# together, and the relative speed is unchanged;
# the velocity is in RUN/bodies.csv (the relative speed needs the liquid's mean velocity from
# the snapshots). mDBC gives the body its no-slip (docs/bodies.md).
name: settling_sphere_3d
dimensions: 3

domain:
  min: [0.0, 0.0, 0.0]
  max: [0.05, 0.05, 0.05]
  periodic: [true, true, true]

fluid:
  density: 1000.0           # kg/m^3
  viscosity: 0.01           # m^2/s
  sound_speed: 4.0          # m/s

forces:
  gravity: [-1.0, 0.0, 0.0]        # m/s^2
  body_force: [1.0168, 0.0, 0.0]   # m/s^2: g (1 + (rho_p / rho - 1) c)

numerics:
  dp: 0.0025                # m
  viscosity: laminar
  walls: mdbc
  density_diffusion: 0.0
  cfl: 0.2

run:
  end_time: 0.3             # s
  output_interval: 0.05     # s
  body_interval: 0.01       # s
  density_tolerance: 0.05

geometry:
  - fluid_block: {min: [0.0, 0.0, 0.0], max: [0.05, 0.05, 0.05]}

solids:
  - {shape: sphere, centre: [0.025, 0.025, 0.025], diameter: 0.02, density: 1500.0}
