# pipe_bingham_3d.yaml: laminar flow of a Bingham plastic in the thesis pipe (chapter 4,
# section 4.5.3): D = 40 mm, L = 70 mm periodic, G = -dp/dx = 1000 Pa/m (wall stress 10 Pa).
#   r0 = 2 tau_y / G (eq 4.4);  u = G (R^2 - r^2)/(4 mu_p) - tau_y (R - r)/mu_p for r >= r0 (4.3),
#   plug G (R - r0)^2 / (4 mu_p) (4.5)
# mu_p = 0.5 Pa s, tau_y = 3 Pa (phi = 0.3, r0 = 6 mm, u_plug = 0.098 m/s), m = 100 s; the cap
# 10 Pa s bounds the unyielded viscosity tau_y m = 300 Pa s and sets dt. The thesis's sweep
# tau_y = 1, 3, 5 Pa runs as overrides (bench/pipe_sweeps.sh): `--set fluid.rheology.yield_stress=5`.
# c0 = 1.5 m/s. dp = 2 mm: 20 particles across.
name: pipe_bingham_3d
dimensions: 3

domain:
  min: [0.0, -0.03, -0.03]
  max: [0.07, 0.03, 0.03]
  periodic: [true, false, false]

fluid:
  density: 1000.0           # kg/m^3
  sound_speed: 1.5          # m/s
  rheology:
    consistency: 0.5        # Pa s (plastic viscosity)
    flow_index: 1.0
    yield_stress: 3.0       # Pa
    papanastasiou: 100.0    # s
    max_viscosity: 10.0     # Pa s

forces:
  body_force: [1.0, 0.0, 0.0]    # m/s^2: G = 1000 Pa/m

numerics:
  dp: 0.002                 # m
  walls: mdbc

run:
  end_time: 1.0             # s
  output_interval: 0.1      # s

analysis:
  reference: bingham
  average_from: 0.8         # s
  bins: 10                  # annuli of one spacing (dp = 2 mm)

geometry:
  - pipe: {centre: [0.0, 0.0], diameter: 0.04, layers: 3, fill: true}
