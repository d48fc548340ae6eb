# The coarse copy of the reproducer that tests/test_bodies.c (test_shifting_next_to_body) runs
# for 1 s: dp = 1.4 mm (7 dp across the circle), 3.5 D box, c0 = 1.5 m/s, here for 2 s. Before
# the fix of 2026-12-24 it failed at 0.54 s; with walls: dbc it ran (L3.5D_dp1.4_c15_dbc*).
#   build/sluice run bench/results/migration_2d/long_box/L3.5D_dp1.4_c15.yaml --backend c --out runs/chk/coarse
name: migration_2d_n050
dimensions: 2

domain:
  min: [0.0, -0.02462]       # m; room for 3 wall layers of dp = 1.4 mm
  max: [0.14, 0.02462]
  periodic: [true, false]

fluid:
  density: 1130.0           # kg/m^3
  viscosity: 5.75e-6        # m^2/s
  sound_speed: 1.5

forces:
  body_force: [2.17e-3, 0.0]
  mean_velocity: 0.0503125

numerics:
  dp: 0.0014
  viscosity: laminar
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2
  precision: float32
  shifting: 2

run:
  end_time: 2.0
  output_interval: 0.1      # s
  body_interval: 0.05

geometry:
  - channel: {y_min: -0.02, y_max: 0.02, layers: 3, fill: true, initial_flow: steady}

solids:
  - {shape: circle, diameter: 0.01, centre: [0.01, -0.01], density: 1130.0, velocity: [0.0566087, 0.0]}
