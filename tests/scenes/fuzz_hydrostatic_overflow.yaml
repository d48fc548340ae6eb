# Regression found by tests/fuzz (docs/hardening.md): density 1e303 and gravity 3.3e19 m/s^2
# each pass their range, but setup's hydrostatic density rho0 (1 + rho0 g depth / B)^(1/7)
# overflowed (rho0 g depth = inf) and the first particles started at rho = inf; the largest
# hydrostatic pressure, density x |gravity| x the domain's diagonal, is refused (line 10).
dimensions: 2
domain: {min: [0.0, 0.0], max: [0.4, 4.0]}
fluid: {density: 1.0e303, sound_speed: 20.0}
forces:
  body_force: [0.0, 0.0]
  gravity: [3.3e19, -200.0]
numerics: {dp: 0.06, precision: float64}
run: {end_time: 1.0, output_interval: 0.001}
geometry:
  - fluid_block: {min: [0.1, 0.0], max: [0.3, 0.01]}
  - fluid_block: {min: [0.2, 0.11], max: [0.3, 0.2]}
