# bench_dam_break_2d.yaml: the 2D dam break of DualSPHysics' validation example, set up so its
# speed can be compared with DualSPHysics 5.4 (issue 7, bench/README.md "Against DualSPHysics").
# A water column 1 m wide and 2 m high (H) collapses in a tank 4 m x 3 m. One layer of DBC wall
# particles, as DualSPHysics' GenCase draws them: 20 000 fluid + 1 002 wall = 21 002 particles
# (DualSPHysics: 21 001). Wendland, h = sqrt(2) dp, Verlet, artificial viscosity 0.02,
# delta-SPH 0.1 (Fourtakas), CFL 0.2. Units SI; every key is described in docs/scene.md.
name: bench_dam_break_2d
dimensions: 2

domain:
  min: [-0.05, -0.05]     # m
  max: [4.05, 3.5]        # m; room above the open top for the splash

fluid:
  density: 1000.0         # kg/m^3
  viscosity: 1.0e-6       # m^2/s
  sound_speed: 88.59      # m/s = 20 sqrt(g H), H = 2 m

forces:
  gravity: [0.0, -9.81]   # m/s^2

numerics:
  dp: 0.01                # m
  h_over_dp: 1.41421356   # sqrt(2)
  kernel: wendland
  viscosity: artificial
  alpha: 0.02
  density_diffusion: 0.1
  cfl: 0.2
  integrator: verlet
  verlet_steps: 40
  walls: dbc

run:
  end_time: 1.5           # s; the surge reaches the far wall at t ~ 1.2 s
  output_interval: 0.05   # s
  density_tolerance: 0.15

geometry:
  - box: {min: [0.0, 0.0], max: [4.0, 3.0], layers: 1, open_top: true}   # the tank
  - fluid_block: {min: [0.0, 0.0], max: [1.0, 2.0]}                      # the water column
