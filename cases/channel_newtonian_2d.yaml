# channel_newtonian_2d.yaml: steady plane Poiseuille flow of a viscous Newtonian liquid in a 2D
# channel 40 mm wide (the thesis pipe diameter D, chapter 4), periodic along x, driven by a
# constant pressure gradient G = -dp/dx = rho * body_force = 100 Pa/m.
# mu = 1 Pa s (nu = 1e-3 m^2/s): u(y) = G (h^2 - y^2) / (2 mu), u_max = 0.02 m/s, Re = rho U 2h/mu
# about 0.5. The slowest start-up mode decays as exp(-pi^2 nu t / (2h)^2) = exp(-6.2 t / s), so
# t = 1.5 s is steady to 1e-4. c0 = 0.25 m/s is 12 x u_max. mDBC walls (numerics.walls).
# dp = 1 mm: 40 particles across. Units SI; keys in docs/scene.md.
name: channel_newtonian_2d
dimensions: 2

domain:
  min: [0.0, -0.008]        # m; x: 16 mm periodic; y: room for 3 wall layers up to dp = 2.6 mm
  max: [0.016, 0.048]
  periodic: [true, false]

fluid:
  density: 1000.0           # kg/m^3
  viscosity: 1.0e-3         # m^2/s (mu = 1 Pa s)
  sound_speed: 0.25         # m/s

forces:
  body_force: [0.1, 0.0]    # m/s^2: G = 100 Pa/m

numerics:
  dp: 0.001                 # m
  viscosity: laminar
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 1.5             # s
  output_interval: 0.05     # s

analysis:
  reference: newtonian
  average_from: 1.2         # s

geometry:
  - channel: {y_min: 0.0, y_max: 0.04, layers: 3, fill: true}
