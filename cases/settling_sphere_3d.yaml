# settling_sphere_3d.yaml: a sphere settling from rest in a viscous liquid at particle Re < 1
# (validation.md 8a; docs/bodies.md). A sphere of d = 8 mm, rho_p = 1500 kg/m^3, in a
# glycerol-like liquid (rho_f = 1260 kg/m^3, mu = 1 Pa s, nu = 7.94e-4 m^2/s) in a closed box
# 40 x 40 x 60 mm (d/W = 0.2). Unbounded Stokes terminal velocity U = (rho_p - rho_f) g d^2 /
# (18 mu) = 8.37 mm/s (Re = 0.084, Oseen correction 1.6 %); the box walls slow it a lot (for a
# cylinder of D = 40 mm Haberman & Sayre give U/U_inf = 0.595; a square box of side 40 mm is
# close to it, not equal). The velocity relaxes in tau = (rho_p + rho_f/2) d^2 / (18 mu) =
# 7.6 ms, so end_time 0.1 s is 13 tau. dp = 1 mm (8 particles across the sphere, ~140 000
# particles): a study, not a test; compare resolutions with --set numerics.dp=...
# Status: not yet validated against the wall-corrected drag law (docs/bodies.md).
name: settling_sphere_3d
dimensions: 3

domain:
  min: [-0.004, -0.004, -0.004]   # m; room for the 3 wall layers
  max: [0.044, 0.044, 0.064]

fluid:
  density: 1260.0           # kg/m^3
  viscosity: 7.94e-4        # m^2/s (mu = 1 Pa s)
  sound_speed: 11.0         # m/s: 10 x sqrt(2 g H) for the hydrostatic column

forces:
  gravity: [0.0, 0.0, -9.81]

numerics:
  dp: 0.001                 # m
  viscosity: laminar
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 0.1             # s
  output_interval: 0.01     # s
  body_interval: 0.001      # s

geometry:
  - box: {min: [0.0, 0.0, 0.0], max: [0.04, 0.04, 0.06], layers: 3}
  - fluid_block: {min: [0.0, 0.0, 0.0], max: [0.04, 0.04, 0.06]}

contacts:
  model: hertz
  solids: {young_modulus: 1.0e9, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}
  walls:  {young_modulus: 1.0e9, poisson_ratio: 0.3, restitution: 0.5, friction: 0.3}

solids:
  - {shape: sphere, centre: [0.02, 0.02, 0.04], diameter: 0.008, density: 1500.0}
