# pipe_hb_3d.yaml: laminar flow of a Herschel-Bulkley fluid in the thesis pipe (chapter 4,
# section 4.5.4: k = 0.2 Pa s^n, tau_y = 3 Pa, m = 1e4 s, n = 0.6 to 1.4), D = 40 mm,
# L = 70 mm periodic, G = -dp/dx = 700 Pa/m (the thesis does not state it; wall stress 7 Pa,
# phi = 0.43, r0 = 2 tau_y / G = 8.6 mm, so the sheared annulus is 5-6 particles thick at
# dp = 2 mm: a thinner one is not resolved, docs/pipe_flow.md).
#   u(r) = n/(n+1) (G/(2k))^(1/n) ((R - r0)^((n+1)/n) - (r - r0)^((n+1)/n)) for r >= r0
# (validation.md 1c; eq 4.8 of the thesis in this form). n = 0.6: u_plug = 0.63 m/s, wall
# viscosity 0.048 Pa s. m = 1e4 s makes the model Herschel-Bulkley to 3e-6 of u_max; the cap
# 2 Pa s then holds the whole plug. The sweep n = 0.6, 0.8, 1.2, 1.4 runs as overrides
# (bench/pipe_sweeps.sh); u_plug is 0.054 m/s at n = 1.4.
# c0 = 7 m/s is 11 x u_plug (it sets dt, 7.4e-5 s). dp = 2 mm: 20 particles across.
# Not steady at end_time: from rest the plug needs more than u_plug / (G/rho) = 0.9 s to reach
# u_plug, and at 0.6 s the flow rate is about a fifth of the steady one (docs/performance.md).
# Run longer (--set run.end_time=...) for a validation.
name: pipe_hb_3d
dimensions: 3

domain:
  min: [0.0, -0.03, -0.03]
  max: [0.07, 0.03, 0.03]
  periodic: [true, false, false]

fluid:
  density: 1000.0           # kg/m^3
  sound_speed: 7.0          # m/s
  rheology:
    consistency: 0.2        # Pa s^n
    flow_index: 0.6
    yield_stress: 3.0       # Pa
    papanastasiou: 1.0e4    # s
    max_viscosity: 2.0      # Pa s

forces:
  body_force: [0.7, 0.0, 0.0]    # m/s^2: G = 700 Pa/m

numerics:
  dp: 0.002                 # m
  walls: mdbc

run:
  end_time: 0.6             # s
  output_interval: 0.1      # s

analysis:
  reference: herschel_bulkley
  average_from: 0.45        # s
  bins: 10                  # annuli of one spacing (dp = 2 mm)

geometry:
  - pipe: {centre: [0.0, 0.0], diameter: 0.04, layers: 3, fill: true}
