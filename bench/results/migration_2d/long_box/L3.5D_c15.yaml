# The fast reproducer of the box-length failure (bench/results/migration_2d/README.md, "Box
# length"): L3.5D.yaml at c0 = 1.5 m/s for 0.4 s. Before the fix of 2026-12-24 (body particles
# took the shift's density change) it failed at 0.32 s; 1 min on one core.
#   build/sluice run bench/results/migration_2d/long_box/L3.5D_c15.yaml --backend c --out runs/chk/c15
name: migration_2d_n050
dimensions: 2

domain:
  min: [0.0, -0.0222]       # m; room for 3 wall layers below y = -0.02 down to dp = 0.7 mm
  max: [0.14, 0.0222]
  periodic: [true, false]

fluid:
  density: 1130.0           # kg/m^3
  viscosity: 5.75e-6        # m^2/s
  sound_speed: 1.5

forces:
  body_force: [2.17e-3, 0.0]
  mean_velocity: 0.0503125

numerics:
  dp: 0.0007
  viscosity: laminar
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2
  precision: float32
  shifting: 2

run:
  end_time: 0.4
  output_interval: 0.4      # s
  body_interval: 0.05

geometry:
  - channel: {y_min: -0.02, y_max: 0.02, layers: 3, fill: true, initial_flow: steady}

solids:
  - {shape: circle, diameter: 0.01, centre: [0.01, -0.01], density: 1130.0, velocity: [0.0566087, 0.0]}
