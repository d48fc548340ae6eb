# Malformed scene for tests/test_scene.c: a channel in a 3D scene: channels are 2D only (line 15)
dimensions: 3
domain:
  min: [0.0, -0.1, 0.0]
  max: [0.4, 1.1, 0.4]
  periodic: [true, false, false]
fluid:
  density: 1000.0
  sound_speed: 1.0
numerics:
  dp: 0.02
run:
  end_time: 1.0
geometry:
  - channel: {y_min: 0.0, y_max: 1.0}
