# pipe_newtonian_3d.yaml: laminar Hagen-Poiseuille flow of a viscous Newtonian liquid in the
# thesis pipe (chapter 4): D = 40 mm, L = 70 mm, periodic along its axis x, driven by a constant
# pressure gradient G = -dp/dx = rho * body_force = 1e4 Pa/m.
# mu = 1 Pa s: u(r) = G (R^2 - r^2) / (4 mu), u_c = 1 m/s, U = 0.5 m/s, Re = rho U D / mu = 20
# (the low end of the thesis's Re 20-1000). The slowest start-up mode decays as
# exp(-lambda_1^2 nu t / R^2) = exp(-14.5 t / s): 0.5 s is steady to 0.1%.
# c0 = 10 m/s is 10 x u_c. mDBC walls with ghost nodes mirrored across the curved wall.
# dp = 2 mm: 20 particles across, 18k particles (a few minutes on a laptop CPU);
# --set numerics.dp=0.001 gives 40 across (the thesis used 0.6 mm on a GPU).
name: pipe_newtonian_3d
dimensions: 3

domain:
  min: [0.0, -0.03, -0.03]  # m; x: the 70 mm periodic length
  max: [0.07, 0.03, 0.03]
  periodic: [true, false, false]

fluid:
  density: 1000.0           # kg/m^3
  viscosity: 1.0e-3         # m^2/s (mu = 1 Pa s)
  sound_speed: 10.0         # m/s

forces:
  body_force: [10.0, 0.0, 0.0]   # m/s^2: G = 1e4 Pa/m

numerics:
  dp: 0.002                 # m
  viscosity: laminar
  walls: mdbc
  density_diffusion: 0.1
  cfl: 0.2

run:
  end_time: 0.5             # s
  output_interval: 0.05     # s

analysis:
  reference: newtonian
  average_from: 0.4         # s
  bins: 10                  # annuli of one spacing (dp = 2 mm)

geometry:
  - pipe: {centre: [0.0, 0.0], diameter: 0.04, layers: 3, fill: true}
