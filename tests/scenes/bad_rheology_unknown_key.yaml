# Malformed scene for tests/test_scene.c: a misspelt rheology key
dimensions: 2
domain:
  min: [0.0, -0.002]
  max: [0.004, 0.012]
  periodic: [true, false]
fluid:
  density: 1000.0
  sound_speed: 1.0
  rheology:
    consistency: 0.1
    yeld_stress: 1.0
    max_viscosity: 10.0
forces:
  body_force: [1.0, 0.0]
numerics:
  dp: 0.0005
run:
  end_time: 1.0
geometry:
  - channel: {y_min: 0.0, y_max: 0.01}
