# Malformed scene for tests/test_scene.c: a channel with domain.periodic[0] false (line 15)
dimensions: 2
domain:
  min: [0.0, -0.1]
  max: [0.4, 1.1]
  periodic: [false, false]
fluid:
  density: 1000.0
  sound_speed: 1.0
numerics:
  dp: 0.02
run:
  end_time: 1.0
geometry:
  - channel: {y_min: 0.0, y_max: 1.0}
