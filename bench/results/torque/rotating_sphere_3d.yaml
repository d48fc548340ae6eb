# The 3D torque check of docs/bodies.md ("Torque"): a sphere of a = 2 mm (4 dp) turned at 2 rad/s
# about z in a periodic box of side 12 mm of still liquid (mu = 2 Pa s), Stokes flow. Unbounded
# liquid: T = -8 pi mu a^3 Omega = -8.042e-7 N m; the box's periodic images are not accounted.
name: rotating_sphere_3d
dimensions: 3
domain: {min: [-0.006, -0.006, -0.006], max: [0.006, 0.006, 0.006], periodic: [true, true, true]}
fluid: {density: 1000.0, viscosity: 2.0e-3, sound_speed: 0.5}
numerics: {dp: 0.0005, viscosity: laminar, walls: mdbc, density_diffusion: 0.1, cfl: 0.2, precision: float32}
run: {end_time: 0.02, output_interval: 0.01, body_interval: 0.001}
geometry:
  - fluid_block: {min: [-0.006, -0.006, -0.006], max: [0.006, 0.006, 0.006]}
solids:
  - {shape: sphere, diameter: 0.004, centre: [0.0, 0.0, 0.0], density: 1000.0, motion: prescribed, angular_velocity: [0.0, 0.0, 2.0]}
