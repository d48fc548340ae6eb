# channel_powerlaw_2d.yaml: steady flow of a shear-thinning power-law liquid (n = 0.5) in a 2D
# channel 40 mm wide, periodic along x, driven by G = -dp/dx = 200 Pa/m (thesis chapter 4,
# power-law cases; validation.md 1c):
#   u(y) = n/(n+1) (G/k)^(1/n) (h^((n+1)/n) - |y|^((n+1)/n)),  u_max = 0.0267 m/s.
# k = 2 Pa s^n: wall stress G h = 4 Pa, wall shear rate 4 1/s, wall viscosity 1 Pa s.
# The viscosity diverges on the centreline (gdot -> 0); the cap 10 Pa s (10 x the wall value)
# binds only where gdot < 0.04 1/s (|y| < 0.1 h) and changes u_max by 0.3%; the regularised
# exact profile (u_hbp of `sluice analyze profile`) includes it. c0 = 0.3 m/s is 11 x u_max.
# dp = 1 mm: 40 particles across. Units SI; keys in docs/scene.md.
name: channel_powerlaw_2d
dimensions: 2

domain:
  min: [0.0, -0.008]        # m; x: 16 mm periodic; y: room for 3 wall layers up to dp = 2.6 mm
  max: [0.016, 0.048]
  periodic: [true, false]

fluid:
  density: 1000.0           # kg/m^3
  sound_speed: 0.3          # m/s
  rheology:
    consistency: 2.0        # Pa s^n
    flow_index: 0.5
    max_viscosity: 10.0     # Pa s

forces:
  body_force: [0.2, 0.0]    # m/s^2: G = 200 Pa/m

numerics:
  dp: 0.001                 # m
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 2.0             # s (the mean velocity changes < 0.1 % after 1.5 s)
  output_interval: 0.05     # s

analysis:
  reference: power_law
  average_from: 1.6         # s

geometry:
  - channel: {y_min: 0.0, y_max: 0.04, layers: 3, fill: true}
