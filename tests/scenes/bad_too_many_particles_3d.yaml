# Malformed scene for tests/test_limits.c: a 1 m^3 tank at dp 0.5 mm: its neighbour grid
# (4.6e8 cells) fits, but ~5.9e9 particles exceed 2^31-1 (line 9).
dimensions: 3
domain: {min: [0.0, 0.0, 0.0], max: [1.0, 1.0, 1.0]}
fluid: {density: 1000.0, sound_speed: 20.0}
forces: {gravity: [0.0, 0.0, -9.81]}
numerics:
  h_over_dp: 1.3
  dp: 0.0005
run: {end_time: 1.0}
geometry:
  - box: {min: [0.05, 0.05, 0.05], max: [0.95, 0.95, 0.95], open_top: true}
  - fluid_block: {min: [0.05, 0.05, 0.05], max: [0.95, 0.95, 0.95]}
