# bench_dam_break_3d.yaml: the 3D dam break of DualSPHysics' example, a water column hitting a
# square obstacle, set up so its speed can be compared with DualSPHysics 5.4 (the 3D twin of
# bench_dam_break_2d.yaml; bench/README.md "Against DualSPHysics"). A water column 0.4 m x
# 0.67 m (the full tank width) x 0.3 m (H) collapses in a tank 1.6 m x 0.67 m x 0.4 m towards a
# fixed column 0.12 m x 0.12 m x 0.45 m. One layer of DBC wall particles for the tank and the
# obstacle, as DualSPHysics' GenCase draws them: 128 310 fluid + 40 392 tank + 2 992 obstacle =
# 171 694 particles (DualSPHysics: 171 496). Cubic spline, h = sqrt(3) dp, Verlet, artificial
# viscosity 0.1, delta-SPH 0.1, CFL 0.2. Units SI; every key is described in docs/scene.md.
name: bench_dam_break_3d
dimensions: 3

domain:
  min: [-0.05, -0.05, -0.05]  # m
  max: [1.65, 0.72, 1.0]      # m; room above the open top and the obstacle for the run-up

fluid:
  density: 1000.0             # kg/m^3
  viscosity: 1.0e-6           # m^2/s
  sound_speed: 33.7           # m/s = 20 sqrt(g H), H = 0.3 m

forces:
  gravity: [0.0, 0.0, -9.81]  # m/s^2, z is up

numerics:
  dp: 0.0085                  # m
  h_over_dp: 1.7320508        # sqrt(3)
  kernel: cubic_spline
  viscosity: artificial
  alpha: 0.1
  density_diffusion: 0.1
  cfl: 0.2
  integrator: verlet
  verlet_steps: 40
  walls: dbc

run:
  end_time: 1.5               # s
  output_interval: 0.05       # s
  density_tolerance: 0.15

geometry:
  - box: {min: [0.0, 0.0, 0.0], max: [1.6, 0.67, 0.4], layers: 1, open_top: true}    # the tank
  - fluid_block: {min: [0.0, 0.0, 0.0], max: [0.4, 0.67, 0.3]}                        # the water column
  - obstacle: {min: [0.9, 0.24, 0.0], max: [1.02, 0.36, 0.45], layers: 1}            # the square column
