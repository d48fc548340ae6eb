# dam_break_3d.yaml: 3D dam break in an open tank, the 3D twin of dam_break_2d.yaml.
# A water column 0.4 m (x) x 0.6 m (y, the full tank width) x 0.3 m (z, H) collapses under
# gravity into a tank 1.6 m x 0.6 m x 0.6 m. Units SI; every key is described in docs/scene.md.
# Values as in 2D: water; c0 = 35 m/s, about 10 x 2 sqrt(g H) with H = 0.3 m;
# dp = 0.02 m (15 particles over H) keeps the particle count moderate (~4e4).
name: dam_break_3d
dimensions: 3

domain:
  min: [-0.1, -0.1, -0.1]   # m; room for the 3 wall layers (0.06 m)
  max: [1.7, 0.7, 0.9]      # m

fluid:
  density: 1000.0           # kg/m^3
  viscosity: 1.0e-6         # m^2/s
  sound_speed: 35.0         # m/s

forces:
  gravity: [0.0, 0.0, -9.81]  # m/s^2, z is up

numerics:
  dp: 0.02                  # m
  h_over_dp: 1.3
  kernel: wendland
  viscosity: artificial
  alpha: 0.1
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 1.0             # s
  output_interval: 0.05     # s
  # |rho/rho0 - 1| above this stops the run. The surge hits the far wall at u ~ 2.9 m/s, a
  # water-hammer spike of about u/c0 = 0.08 in the corner (about 0.04 measured at dp = 0.02), so
  # the guard sits well above that.
  density_tolerance: 0.15

geometry:
  - box: {min: [0.0, 0.0, 0.0], max: [1.6, 0.6, 0.6], layers: 3, open_top: true}  # the tank
  - fluid_block: {min: [0.0, 0.0, 0.0], max: [0.4, 0.6, 0.3]}                     # the column
