# Malformed scene for tests/test_scene.c: a reference profile without a channel or pipe
dimensions: 2
domain: {min: [0.0, 0.0], max: [1.0, 1.0]}
fluid: {density: 1000.0, sound_speed: 20.0}
forces: {body_force: [1.0, 0.0]}
numerics: {dp: 0.02}
run: {end_time: 1.0}
analysis:
  reference: newtonian
geometry:
  - box: {min: [0.1, 0.1], max: [0.9, 0.9]}
  - fluid_block: {min: [0.1, 0.1], max: [0.5, 0.5]}
