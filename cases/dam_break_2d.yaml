# dam_break_2d.yaml: 2D dam break in an open tank (the classic SPH benchmark).
# A water column 0.4 m wide and 0.3 m high (H) collapses under gravity into a tank
# 1.6 m x 1.0 m. Units SI; every key is described in docs/scene.md.
# Values: water (density 1000 kg/m^3, kinematic viscosity 1e-6 m^2/s); weakly compressible
# sound speed c0 = 35 m/s, about 10 x the largest expected velocity 2 sqrt(g H) = 3.4 m/s
# (H = 0.3 m), so that density varies by about 1%; dp = 0.01 m gives 30 particles over H.
name: dam_break_2d
dimensions: 2

domain:
  min: [-0.05, -0.05]     # m; leaves room for the 3 wall layers (3 x dp = 0.03 m)
  max: [1.65, 1.2]        # m; space above the open top for splashes

fluid:
  density: 1000.0         # kg/m^3
  viscosity: 1.0e-6       # m^2/s (kinematic, water)
  sound_speed: 35.0       # m/s, ~10 x 2 sqrt(g H)

forces:
  gravity: [0.0, -9.81]   # m/s^2

numerics:
  dp: 0.01                # m
  h_over_dp: 1.3
  kernel: wendland
  viscosity: artificial
  alpha: 0.1              # artificial viscosity coefficient
  density_diffusion: 0.1  # delta-SPH coefficient
  cfl: 0.2

run:
  end_time: 1.0           # s
  output_interval: 0.05   # s
  # |rho/rho0 - 1| above this stops the run. The surge hits the far wall at u ~ 2.9 m/s, a
  # water-hammer spike of about u/c0 = 0.08 in the corner (0.068 measured at dp = 0.01), so
  # the guard sits well above that.
  density_tolerance: 0.15

geometry:
  - box: {min: [0.0, 0.0], max: [1.6, 1.0], layers: 3, open_top: true}   # the tank
  - fluid_block: {min: [0.0, 0.0], max: [0.4, 0.3]}                      # the water column
