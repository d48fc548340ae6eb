# Malformed scene for tests/test_limits.c: a 1e12 m domain holds few particles (a block 1e6 m long,
# 1e-6 m thin) but its neighbour grid would have ~1.5e15 cells of 2h (limit 1e9; line 5). Setup used
# to cast the cell count to int (wrapping) before its own check.
dimensions: 2
domain: {min: [0.0, 0.0], max: [1.0e12, 1.0]}
fluid: {density: 1000.0, sound_speed: 20.0}
numerics: {dp: 0.01}
run: {end_time: 1.0}
geometry:
  - fluid_block: {min: [0.0, 0.1], max: [1.0e6, 0.100001]}
