# channel_bingham_2d.yaml: steady flow of a Bingham plastic in a 2D channel 40 mm wide,
# periodic along x, driven by G = -dp/dx = 50 Pa/m (thesis chapter 4, Bingham cases;
# validation.md 1c, Buckingham form):
#   plug half-width y0 = tau_y / G = 6 mm (phi = tau_y / tau_w = 0.3),
#   u(y) = G/(2 mu_p) ((h^2 - y^2) - 2 y0 (h - |y|)) for |y| >= y0, plug G (h - y0)^2 / (2 mu_p).
# mu_p = 0.5 Pa s, tau_y = 0.3 Pa, Papanastasiou m = 100 s: the unyielded viscosity tau_y m
# = 30 Pa s is capped at 10 Pa s (20 x mu_p), which sets the time step (0.125 h^2 rho / 10).
# u_plug = 0.0098 m/s; c0 = 0.15 m/s is 15 x that. dp = 1 mm: 40 particles across.
name: channel_bingham_2d
dimensions: 2

domain:
  min: [0.0, -0.008]        # m; x: 16 mm periodic; y: room for 3 wall layers up to dp = 2.6 mm
  max: [0.016, 0.048]
  periodic: [true, false]

fluid:
  density: 1000.0           # kg/m^3
  sound_speed: 0.15         # m/s
  rheology:
    consistency: 0.5        # Pa s (plastic viscosity, n = 1)
    flow_index: 1.0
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
  end_time: 3.0             # s
  output_interval: 0.1      # s

analysis:
  reference: bingham
  average_from: 2.5         # s

geometry:
  - channel: {y_min: 0.0, y_max: 0.04, layers: 3, fill: true}
