# Valid 3D scene for tests/test_scene.c: an empty off-axis pipe holding a fluid block whose
# corners lie inside the circle (corner distance 0.0042 < R = 0.005): the overlap check is exact
# for circles (bad_pipe_overlap.yaml pokes the corners into the wall ring).
dimensions: 3
domain: {min: [0.0, -0.007, -0.008], max: [0.004, 0.009, 0.007], periodic: [true, false, false]}
fluid: {density: 1000.0, sound_speed: 1.0}
numerics: {dp: 0.0005}
run: {end_time: 1.0}
geometry:
  - pipe: {centre: [0.001, -0.0005], diameter: 0.01, fill: false}
  - fluid_block: {min: [0.0, -0.002, -0.0035], max: [0.004, 0.004, 0.0025]}
