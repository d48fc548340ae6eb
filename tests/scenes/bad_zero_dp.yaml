# Malformed scene for tests/test_limits.c: numerics.dp 0 (line 7) would divide every extent by 0.
dimensions: 2
domain: {min: [0.0, 0.0], max: [1.0, 1.0]}
fluid: {density: 1000.0, sound_speed: 20.0}
numerics:
  h_over_dp: 1.3
  dp: 0.0
run: {end_time: 1.0}
geometry:
  - fluid_block: {min: [0.1, 0.1], max: [0.5, 0.5]}
