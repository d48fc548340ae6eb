# collision_spheres_3d.yaml: two glass spheres collide head-on in still water (DEM contact in a
# liquid, thesis 3.5-3.6; docs/bodies.md "Contacts"). A closed box 40 x 20 x 20 mm full of
# water, no gravity; spheres of 6 mm (6 dp across) start 6 mm apart and approach at 0.1 m/s
# each. The liquid slows them (added mass, pressure in the closing gap) and the Hertz contact
# (glass, E = 63 GPa, e = 0.9) sends them back; the eq 5.11 limit shrinks dt to ~1e-6 s only
# while they touch. RUN/bodies.csv holds their velocities before and after.
# ~31,000 particles (16,000 fluid); about 70 s on 2 cores with the C backend. Measured: the
# liquid slows them to 0.069 m/s each before they touch at t = 0.039 s; they leave at
# 0.059 m/s (0.86 of the approach: e = 0.9 less the liquid's drag during the contact) and the
# liquid then brakes them to 0.017 m/s by t = 0.08 s.
name: collision_spheres_3d
dimensions: 3

domain:
  min: [-0.004, -0.004, -0.004]   # m; room for the 3 wall layers
  max: [0.044, 0.024, 0.024]

fluid:
  density: 1000.0           # kg/m^3
  viscosity: 1.0e-6         # m^2/s (water)
  sound_speed: 3.0          # m/s: 30 x the sphere speed (the gap refills as they rebound)

forces:
  gravity: [0.0, 0.0, 0.0]

numerics:
  dp: 0.001                 # m
  viscosity: laminar
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 0.08            # s
  output_interval: 0.01     # s
  body_interval: 0.0005     # s
  density_tolerance: 0.1

geometry:
  - box: {min: [0.0, 0.0, 0.0], max: [0.04, 0.02, 0.02], layers: 3}
  - fluid_block: {min: [0.0, 0.0, 0.0], max: [0.04, 0.02, 0.02]}

contacts:
  model: hertz
  solids: {young_modulus: 6.3e10, poisson_ratio: 0.24, restitution: 0.9, friction: 0.3}   # glass
  walls:  {young_modulus: 6.3e10, poisson_ratio: 0.24, restitution: 0.9, friction: 0.3}

solids:
  - {shape: sphere, centre: [0.014, 0.01, 0.01], diameter: 0.006, density: 2500.0, velocity: [0.1, 0.0, 0.0]}
  - {shape: sphere, centre: [0.026, 0.01, 0.01], diameter: 0.006, density: 2500.0, velocity: [-0.1, 0.0, 0.0]}
