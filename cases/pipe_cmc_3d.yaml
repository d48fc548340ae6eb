# pipe_cmc_3d.yaml: single-phase laminar flow of the 0.8 wt% CMC carrier fluid of thesis
# chapter 6 (section 6.5: HBP with tau_y = 6.4 Pa, n = 0.89, m = 10 s) in the D = 40 mm pipe,
# L = 70 mm periodic, driven by G = -dp/dx = 1600 Pa/m (wall stress G R / 2 = 16 Pa, so
# tau_y / tau_w = 0.4 and the Herschel-Bulkley plug radius is 2 tau_y / G = 8 mm).
# The thesis states neither k nor G; k = 1 Pa s^n with this G gives a mean velocity of about
# 0.05 m/s, near the 0.056-0.092 m/s of its experiments (Table 6.1). (With phi = 0.64 the
# sheared annulus would be under 4 particles thick at dp = 2 mm: too thin to resolve.)
# m = 10 s is a soft regularisation: the flow differs from the ideal Herschel-Bulkley profile
# (reference below); `sluice analyze profile` also prints the error against the exact
# regularised profile. The viscosity cap 10 Pa s bounds the unyielded core (tau_y m = 64 Pa s)
# and sets the time step (0.125 h^2 rho / 10 = 8.5e-5 s at dp = 2 mm).
# c0 = 1.5 m/s. dp = 2 mm: 20 particles across, 18.7k particles, 7100 steps (about 10 minutes
# on 2 CPU cores). The profile uses 10 annuli (2 mm, one spacing: narrower ones near the axis
# hold no lattice point at this dp).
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
    consistency: 1.0        # Pa s^n
    flow_index: 0.89
    yield_stress: 6.4       # Pa
    papanastasiou: 10.0     # s
    max_viscosity: 10.0     # Pa s

forces:
  body_force: [1.6, 0.0, 0.0]    # m/s^2: G = 1600 Pa/m

numerics:
  dp: 0.002                 # m
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 0.6             # s
  output_interval: 0.05     # s

analysis:
  reference: herschel_bulkley
  average_from: 0.45        # s
  bins: 10                  # annuli of one spacing (dp = 2 mm)

geometry:
  - pipe: {centre: [0.0, 0.0], diameter: 0.04, layers: 3, fill: true}
