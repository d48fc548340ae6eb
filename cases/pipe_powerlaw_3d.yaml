# pipe_powerlaw_3d.yaml: laminar flow of a power-law liquid in the thesis pipe (chapter 4,
# section 4.5.2): D = 40 mm, L = 70 mm periodic, driven by G = -dp/dx = 400 Pa/m.
#   u(r) = n/(n+1) (G/(2k))^(1/n) (R^((n+1)/n) - r^((n+1)/n))       (validation.md 1c; the
#   thesis's eq 4.2 is misprinted)
# n = 0.5, k = 1 Pa s^n: u_c = 0.107 m/s, wall stress G R/2 = 4 Pa, wall shear rate 16 1/s,
# wall viscosity 0.25 Pa s; the cap 2.5 Pa s binds only where gdot < 0.16 1/s (r < 0.1 R).
# The thesis's sweep n = 0.5, 0.8, 1.3, 1.7 runs as overrides of this scene
# (bench/pipe_sweeps.sh): `--set fluid.rheology.flow_index=1.3`; u_c falls to 0.028 m/s at 1.7.
# c0 = 1.5 m/s is 14 x u_c. dp = 2 mm: 20 particles across.
name: pipe_powerlaw_3d
dimensions: 3

domain:
  min: [0.0, -0.03, -0.03]
  max: [0.07, 0.03, 0.03]
  periodic: [true, false, false]

fluid:
  density: 1000.0           # kg/m^3
  sound_speed: 1.5          # m/s
  rheology:
    consistency: 1.0        # Pa s^n
    flow_index: 0.5
    max_viscosity: 2.5      # Pa s

forces:
  body_force: [0.4, 0.0, 0.0]    # m/s^2: G = 400 Pa/m

numerics:
  dp: 0.002                 # m
  walls: mdbc

run:
  end_time: 1.5             # s
  output_interval: 0.1      # s

analysis:
  reference: power_law
  average_from: 1.2         # s
  bins: 10                  # annuli of one spacing (dp = 2 mm)

geometry:
  - pipe: {centre: [0.0, 0.0], diameter: 0.04, layers: 3, fill: true}
