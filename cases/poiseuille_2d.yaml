# poiseuille_2d.yaml: start-up of plane Poiseuille flow between two fixed plates, the test of
# Morris, Fox & Zhu (1997), J. Comput. Phys. 136, 214-226.
# Plates at y = 0 and y = L = 1e-3 m; the flow along x is periodic and driven by a constant
# body force F = 2e-4 m/s^2. With nu = 1e-6 m^2/s the steady profile is
#   u(y) = F / (2 nu) y (L - y),  u_max = F L^2 / (8 nu) = 2.5e-5 m/s  (Re = u_max L / nu = 0.025),
# the slowest start-up mode decays as exp(-pi^2 nu t / L^2), with L^2/nu = 1 s.
# c0 = 1e-3 m/s is 40 x u_max (weakly compressible: c0 >= 10 x the largest velocity).
# dp = 5e-5 m gives 20 particles across the channel. Units SI; keys in docs/scene.md.
name: poiseuille_2d
dimensions: 2

domain:
  min: [0.0, -0.0002]       # m; x length 5e-4 m = 10 dp (periodic); y room for 3 wall layers
  max: [0.0005, 0.0012]     # m
  periodic: [true, false]

fluid:
  density: 1000.0           # kg/m^3
  viscosity: 1.0e-6         # m^2/s
  sound_speed: 0.001        # m/s, 40 x u_max

forces:
  gravity: [0.0, 0.0]       # m/s^2
  body_force: [2.0e-4, 0.0] # m/s^2 per unit mass, drives the flow along x

numerics:
  dp: 5.0e-5                # m
  h_over_dp: 1.3
  kernel: wendland
  viscosity: laminar        # physical viscosity (Lo & Shao / Morris form)
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 1.0             # s, about L^2/nu: close to the steady state
  output_interval: 0.05     # s

geometry:
  - channel: {y_min: 0.0, y_max: 0.001, layers: 3, fill: true}
