# Valid 3D scene for tests/test_scene.c using every new key: a Herschel-Bulkley fluid in a
# periodic pipe (diameter 0.01 m, 20 dp across) with mDBC walls and an analysis section.
dimensions: 3
domain:
  min: [0.0, -0.007, -0.007]
  max: [0.004, 0.007, 0.007]      # x: 8 dp (periodic); y, z: the wall square +- 0.0065 fits
  periodic: [true, false, false]
fluid:
  density: 1000.0
  sound_speed: 1.0
  rheology:
    consistency: 0.5              # Pa s^n
    flow_index: 0.6
    yield_stress: 2.0             # Pa
    papanastasiou: 1000.0         # s
    max_viscosity: 100.0          # Pa s
forces:
  body_force: [2.0, 0.0, 0.0]     # wall stress rho F R / 2 = 5 Pa > yield stress
numerics:
  dp: 0.0005
  walls: mdbc
run:
  end_time: 2.0
analysis:
  reference: herschel_bulkley
  average_from: 1.5
  bins: 25
geometry:
  - pipe: {centre: [0.0, 0.0], diameter: 0.01, layers: 3, fill: true}
