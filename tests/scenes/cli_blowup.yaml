# Scene for tests/test_cli.c: fails the health check within a few dozen steps.
# A small block of water with no walls under strong gravity falls out through the bottom of
# the domain (the reason: the particle left the domain); nothing else in it is unusual.
name: cli_blowup
dimensions: 2
domain:
  min: [0.0, 0.0]
  max: [0.4, 0.4]
fluid:
  density: 1000.0
  sound_speed: 20.0
forces:
  gravity: [0.0, -200.0]
numerics:
  dp: 0.02
run:
  end_time: 1.0
  output_interval: 0.001
geometry:
  - fluid_block: {min: [0.1, 0.0], max: [0.3, 0.1]}
