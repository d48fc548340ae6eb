# Malformed scene for tests/test_scene.c: the run section (required) is missing
dimensions: 2
domain:
  min: [0.0, 0.0]
  max: [1.0, 1.0]
fluid:
  density: 1000.0
  sound_speed: 20.0
numerics:
  dp: 0.02
geometry:
  - box: {min: [0.1, 0.1], max: [0.9, 0.9]}
  - fluid_block: {min: [0.1, 0.1], max: [0.5, 0.5]}
