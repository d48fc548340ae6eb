# Malformed scene for tests/test_limits.c: density 1e39 is a finite double but beyond the
# largest float32 (3.4e38), the default numerics.precision of the kernels (line 7).
dimensions: 2
domain: {min: [0.0, 0.0], max: [1.0, 1.0]}
fluid:
  sound_speed: 1.0e-10
  density: 1.0e39
numerics: {dp: 0.02}
run: {end_time: 1.0}
geometry:
  - fluid_block: {min: [0.1, 0.1], max: [0.5, 0.5]}
