# Scene for tests/test_cli.c: fails the density health check within a few hundred steps.
# A block of water starts 0.1 m above the floor of a closed tank under 200 m/s^2 gravity; it
# lands at about 6 m/s, and the water-hammer density spike u/c0 ~ 0.3 exceeds the tolerance.
name: cli_slam
dimensions: 2
domain:
  min: [-0.1, -0.1]
  max: [0.5, 0.5]
fluid:
  density: 1000.0
  sound_speed: 20.0
forces:
  gravity: [0.0, -200.0]
numerics:
  dp: 0.02
run:
  end_time: 1.0
  output_interval: 0.01
  density_tolerance: 0.1
geometry:
  - box: {min: [0.0, 0.0], max: [0.4, 0.4], layers: 3}
  - fluid_block: {min: [0.1, 0.1], max: [0.3, 0.2]}
