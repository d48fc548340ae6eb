# Regression found by tests/fuzz (docs/hardening.md): sound_speed 2e-299 passes "> 0", but
# sound_speed^2 x density / 7 (the Tait stiffness) underflows to 0 and setup divided by it
# (line 8); the loader now refuses it.
dimensions: 2
domain: {min: [0.0, 0.0], max: [0.4, 0.4]}
fluid:
  density: 1000.0
  sound_speed: 2.0e-299
forces: {gravity: [0.0, -200.0]}
numerics: {dp: 0.03}
run: {end_time: 1.0, output_interval: 0.001}
geometry:
  - fluid_block: {min: [0.1, 0.0], max: [0.3, 0.1]}
