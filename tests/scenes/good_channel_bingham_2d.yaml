# Valid 2D scene for tests/test_scene.c: a Bingham fluid (Herschel-Bulkley with flow_index 1)
# in a periodic channel 0.01 m wide (20 dp), mDBC walls, compared against the Bingham profile.
dimensions: 2
domain:
  min: [0.0, -0.002]
  max: [0.004, 0.012]
  periodic: [true, false]
fluid:
  density: 1000.0
  sound_speed: 1.0                # ~12 x u_max = 0.08 m/s
  rheology: {consistency: 0.1, yield_stress: 1.0, papanastasiou: 1000.0, max_viscosity: 50.0}
forces:
  body_force: [1.0, 0.0]          # wall stress rho F H/2 = 5 Pa > yield stress 1 Pa
numerics:
  dp: 0.0005
  walls: mdbc
run:
  end_time: 2.0
analysis:
  reference: bingham
geometry:
  - channel: {y_min: 0.0, y_max: 0.01, layers: 3}
