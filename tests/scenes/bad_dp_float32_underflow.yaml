# Malformed scene for tests/test_scene.c: dp 1e-19 m passes every range and the particle count
# (10000), but in float32 the kernels' distance guard 0.01 h^2 = 1.7e-40 is subnormal and the
# squared distances between neighbours underflow (line 6).
dimensions: 2
domain: {min: [0.0, 0.0], max: [1.0e-17, 1.0e-17]}
numerics: {dp: 1.0e-19}
fluid: {density: 1000.0, sound_speed: 20.0}
run: {end_time: 1.0}
geometry:
  - fluid_block: {min: [0.0, 0.0], max: [1.0e-17, 1.0e-17]}
