# Malformed scene for tests/test_scene.c, of the class of fuzz_tait_underflow.yaml: density
# 1e-300 x dp^3 underflows (the particle mass, 1e-315, is subnormal); refused at fluid.density
# (line 7).
dimensions: 3
domain: {min: [0.0, 0.0, 0.0], max: [0.001, 0.001, 0.001]}
fluid:
  density: 1.0e-300
  sound_speed: 1.0e100
numerics: {dp: 1.0e-5, precision: float64}
run: {end_time: 1.0}
geometry:
  - fluid_block: {min: [0.0, 0.0, 0.0], max: [0.0005, 0.0005, 0.0005]}
