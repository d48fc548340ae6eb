# Malformed scene for tests/test_scene.c: an obstacle taller than the domain
dimensions: 2
domain: {min: [-0.1, -0.1], max: [1.1, 0.6]}
fluid: {density: 1000, sound_speed: 30}
numerics: {dp: 0.02}
run: {end_time: 0.1}
geometry:
  - box: {min: [0, 0], max: [1.0, 0.5], layers: 3, open_top: true}
  - fluid_block: {min: [0, 0], max: [0.4, 0.3]}
  - obstacle: {min: [0.6, 0.0], max: [0.7, 0.8]}
