# hydrostatic_2d.yaml: still water in a tank, the hydrostatic-pressure test.
# Water 0.5 m deep (H) at rest in a tank 1.0 m x 0.6 m; the run checks that the pressure
# settles to p = rho g (H - y) and the particles stay at rest (no spurious currents).
# Values: water; c0 = 25 m/s, about 11 x sqrt(g H) = 2.2 m/s (a wave speed; nothing moves
# faster in this test); dp = 0.02 m (25 particles over H); artificial viscosity alpha = 0.05
# damps the start-up pressure waves. Units SI; every key is described in docs/scene.md.
name: hydrostatic_2d
dimensions: 2

domain:
  min: [-0.1, -0.1]         # m; room for the 3 wall layers (0.06 m)
  max: [1.1, 0.8]           # m

fluid:
  density: 1000.0           # kg/m^3
  viscosity: 1.0e-6         # m^2/s
  sound_speed: 25.0         # m/s

forces:
  gravity: [0.0, -9.81]     # m/s^2

numerics:
  dp: 0.02                  # m
  h_over_dp: 1.3
  kernel: wendland
  viscosity: artificial
  alpha: 0.05
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 5.0             # s, many sloshing periods: long enough to see it settle
  output_interval: 0.25     # s
  density_tolerance: 0.1

geometry:
  - box: {min: [0.0, 0.0], max: [1.0, 0.6], layers: 3, open_top: true}   # the tank
  - fluid_block: {min: [0.0, 0.0], max: [1.0, 0.5]}                      # the water
