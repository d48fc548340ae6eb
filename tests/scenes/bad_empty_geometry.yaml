# Malformed scene for tests/test_scene.c: geometry is an empty list (line 13)
dimensions: 2
domain:
  min: [0.0, 0.0]
  max: [1.0, 1.0]
fluid:
  density: 1000.0
  sound_speed: 20.0
numerics:
  dp: 0.02
run:
  end_time: 1.0
geometry: []
