# Malformed scene for tests/test_limits.c: layers 1e300 (line 12) is refused as an integer out of
# range before any wall is generated.
dimensions: 2
domain: {min: [0.0, 0.0], max: [1.0, 1.0]}
fluid: {density: 1000.0, sound_speed: 20.0}
numerics: {dp: 0.02}
run: {end_time: 1.0}
geometry:
  - box:
      min: [0.1, 0.1]
      max: [0.9, 0.9]
      layers: 1.0e300
  - fluid_block: {min: [0.1, 0.1], max: [0.5, 0.5]}
