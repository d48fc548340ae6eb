# Malformed scene for tests/test_scene.c: a pipe centre with three coordinates
dimensions: 3
domain:
  min: [0.0, -0.007, -0.007]
  max: [0.004, 0.007, 0.007]
  periodic: [true, false, false]
fluid:
  density: 1000.0
  sound_speed: 1.0
numerics:
  dp: 0.0005
run:
  end_time: 1.0
geometry:
  - pipe: {centre: [0.0, 0.0, 0.0], diameter: 0.01}
