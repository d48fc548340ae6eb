# Malformed scene for tests/test_scene.c: periodic x length 0.1 < 3*2h = 3*2*1.3*0.02 = 0.156 (line 6)
dimensions: 2
domain:
  min: [0.0, -0.1]
  max: [0.1, 1.1]
  periodic: [true, false]
fluid:
  density: 1000.0
  sound_speed: 1.0
numerics:
  dp: 0.02
run:
  end_time: 1.0
geometry:
  - channel: {y_min: 0.0, y_max: 1.0}
