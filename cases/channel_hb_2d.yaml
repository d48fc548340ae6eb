# channel_hb_2d.yaml: steady flow of a Herschel-Bulkley fluid (shear-thinning, n = 0.6, with a
# yield stress) in a 2D channel 40 mm wide, periodic along x, driven by G = 50 Pa/m (thesis
# chapter 4, Herschel-Bulkley cases; validation.md 1c):
#   y0 = tau_y / G = 6 mm (phi = 0.3),
#   u(y) = n/(n+1) (G/k)^(1/n) ((h - y0)^((n+1)/n) - (|y| - y0)^((n+1)/n)) for |y| >= y0.
# k = 1 Pa s^n, tau_y = 0.3 Pa, m = 100 s; the cap 10 Pa s bounds the plug viscosity and sets
# the time step. u_plug = 2.9 mm/s; c0 = 0.05 m/s is 17 x that. dp = 1 mm: 40 across.
name: channel_hb_2d
dimensions: 2

domain:
  min: [0.0, -0.008]        # m; x: 16 mm periodic; y: room for 3 wall layers up to dp = 2.6 mm
  max: [0.016, 0.048]
  periodic: [true, false]

fluid:
  density: 1000.0           # kg/m^3
  sound_speed: 0.05         # m/s
  rheology:
    consistency: 1.0        # Pa s^n
    flow_index: 0.6
    yield_stress: 0.3       # Pa
    papanastasiou: 100.0    # s
    max_viscosity: 10.0     # Pa s

forces:
  body_force: [0.05, 0.0]   # m/s^2: G = 50 Pa/m

numerics:
  dp: 0.001                 # m
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 1.2             # s (steady from 0.8 s: the mean velocity changes < 0.1 % after it)
  output_interval: 0.1      # s

analysis:
  reference: herschel_bulkley
  average_from: 0.8         # s

geometry:
  - channel: {y_min: 0.0, y_max: 0.04, layers: 3, fill: true}
