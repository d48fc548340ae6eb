# fluid block reaching into the tank's floor: particles would coincide with wall particles
dimensions: 2
domain: {min: [-0.1, -0.1], max: [1.1, 1.1]}
fluid: {density: 1000, sound_speed: 30}
numerics: {dp: 0.02}
run: {end_time: 0.1}
geometry:
  - box: {min: [0, 0], max: [1.0, 1.0], layers: 3}
  - fluid_block: {min: [0, -0.04], max: [0.4, 0.3]}
