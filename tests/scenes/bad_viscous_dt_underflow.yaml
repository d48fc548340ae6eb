# Malformed scene for tests/test_scene.c, of the class of fuzz_tait_underflow.yaml: laminar
# viscosity 1e305 makes the viscous time step C h^2 / nu subnormal (the run would never
# advance); refused at fluid.viscosity (line 8).
dimensions: 2
domain: {min: [0.0, 0.0], max: [1.0, 1.0]}
fluid:
  density: 1000.0
  viscosity: 1.0e305
  sound_speed: 20.0
numerics: {dp: 0.02, viscosity: laminar, precision: float64}
run: {end_time: 1.0}
geometry:
  - fluid_block: {min: [0.1, 0.1], max: [0.5, 0.5]}
