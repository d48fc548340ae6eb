# pipe_cmc_3d.yaml: single-phase laminar flow of the 0.8 wt% CMC carrier fluid of thesis
# chapter 6 (section 6.5: HBP with tau_y = 6.4 Pa, n = 0.89, m = 10 s) in the D = 40 mm pipe,
# L = 70 mm periodic, driven by G = -dp/dx = 1000 Pa/m (wall stress G R / 2 = 10 Pa, so
# tau_y / tau_w = 0.64 and the Herschel-Bulkley plug radius is 2 tau_y / G = 12.8 mm).
# The thesis does not state k; k = 0.2 Pa s^n (its Herschel-Bulkley cases, chapter 4) gives
# mean velocities near the 0.06-0.09 m/s of its experiments (Table 6.1).
# m = 10 s is a soft regularisation: the flow differs from the ideal Herschel-Bulkley profile
# (reference below); `sluice analyze profile` also prints the error against the exact
# regularised profile. The viscosity cap 10 Pa s bounds the unyielded core (tau_y m = 64 Pa s)
# and sets the time step (0.125 h^2 rho / 10 = 8.5e-5 s at dp = 2 mm).
# c0 = 1.5 m/s. dp = 2 mm: 20 particles across, 18.7k particles, 14200 steps.
name: pipe_cmc_3d
dimensions: 3

domain:
  min: [0.0, -0.03, -0.03]
  max: [0.07, 0.03, 0.03]
  periodic: [true, false, false]

fluid:
  density: 1000.0           # kg/m^3
  sound_speed: 1.5          # m/s
  rheology:
    consistency: 0.2        # Pa s^n
    flow_index: 0.89
    yield_stress: 6.4       # Pa
    papanastasiou: 10.0     # s
    max_viscosity: 10.0     # Pa s

forces:
  body_force: [1.0, 0.0, 0.0]    # m/s^2: G = 1000 Pa/m

numerics:
  dp: 0.002                 # m
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 1.2             # s (the mean velocity is steady from about 0.8 s)
  output_interval: 0.1      # s

analysis:
  reference: herschel_bulkley
  average_from: 0.9         # s

geometry:
  - pipe: {centre: [0.0, 0.0], diameter: 0.04, layers: 3, fill: true}
