# two fluid blocks sharing space
dimensions: 2
domain: {min: [-0.1, -0.1], max: [1.1, 1.1]}
fluid: {density: 1000, sound_speed: 30}
numerics: {dp: 0.02}
run: {end_time: 0.1}
geometry:
  - box: {min: [0, 0], max: [1.0, 1.0], layers: 3}
  - fluid_block: {min: [0, 0], max: [0.4, 0.3]}
  - fluid_block: {min: [0.3, 0], max: [0.6, 0.2]}
