# The torque check of docs/bodies.md ("Torque"): the migration channel (D = 40 mm, L = 70 mm) at
# Re = 1 (nu = 2e-3 m^2/s, the same mean velocity 0.0503 m/s, so the body force is 350 x the
# case's), a free neutrally buoyant circle of d = 4 mm at r/R = -0.5 moving with the liquid.
# Torque-free in Stokes flow it should turn at half the local shear rate, f |y| / (2 nu) =
# 1.887 rad/s (clockwise: wz < 0). Finer: --set numerics.dp=0.0005 or 0.00035.
name: spin_channel_re1
dimensions: 2
domain: {min: [0.0, -0.0222], max: [0.07, 0.0222], periodic: [true, false]}
fluid: {density: 1130.0, viscosity: 0.002, sound_speed: 0.75}
forces: {body_force: [0.754687, 0.0], mean_velocity: 0.0503125}
numerics: {dp: 0.0007, viscosity: laminar, walls: mdbc, density_diffusion: 0.1, cfl: 0.2, precision: float32, shifting: 2}
run: {end_time: 0.1, output_interval: 0.05, body_interval: 0.002}
geometry:
  - channel: {y_min: -0.02, y_max: 0.02, layers: 3, fill: true, initial_flow: steady}
solids:
  - {shape: circle, diameter: 0.004, centre: [0.01, -0.01], density: 1130.0, velocity: [0.0566016, 0.0]}
