name: cylinder_array_80_true
dimensions: 2
domain: {min: [0.0, 0.0], max: [0.1, 0.1], periodic: [true, true]}
fluid: {density: 1000.0, viscosity: 0.01, sound_speed: 2.0}
forces: {body_force: [0.35, 0.0]}
numerics: {dp: 0.00125, viscosity: laminar, density_diffusion: 0.1, cfl: 0.2, walls: mdbc, kernel_correction: true}
run: {end_time: 1.0, density_tolerance: 0.05, output_interval: 0.5, body_interval: 0.01}
geometry:
  - fluid_block: {min: [0.0, 0.0], max: [0.1, 0.1]}
solids:
  - {shape: circle, centre: [0.05, 0.05], diameter: 0.04, density: 1000, motion: fixed}
