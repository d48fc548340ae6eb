#!/usr/bin/env python3
"""Writes the circular Couette scenes of docs/bodies.md ("Torque") for one particle spacing:
a circle of a = 2 mm inside a ring (a cluster of the lattice points from b + dp/2 to
b + 3.5 dp, b = 8 mm) in a periodic box of liquid (rho 1000, nu 2e-3), Stokes flow.

usage: couette_scenes.py DP OUTDIR [FLOW_INDEX]
  FLOW_INDEX n != 1: a power-law liquid instead, k chosen so that mu = 2 Pa s at the ring (as
  test_couette_torque_power_law); the exact torque is then -2 pi k X^n,
  X = (2 Omega / n) / (a^(-2/n) - b^(-2/n)), which the script prints.
  OUTDIR/ring.csv, OUTDIR/turning_circle.yaml (circle turned at 2 rad/s, ring fixed: the torque
  on the circle against -4 pi mu Omega a^2 b^2 / (b^2 - a^2), as tests/test_bodies.c
  test_couette_torque does) and OUTDIR/turning_ring.yaml (ring turned at 2 rad/s, circle free:
  it should turn with the liquid's rigid rotation)."""
import math
import os
import sys

if len(sys.argv) not in (3, 4):
    sys.exit(__doc__)
dp, out = float(sys.argv[1]), sys.argv[2]
n_index = float(sys.argv[3]) if len(sys.argv) == 4 else 1.0
os.makedirs(out, exist_ok=True)
a, b, omega, mu = 0.002, 0.008, 2.0, 2.0
if n_index == 1.0:
    fluid = "{density: 1000.0, viscosity: 2.0e-3, sound_speed: 0.5}"
    exact = -4 * math.pi * mu * omega * a * a * b * b / (b * b - a * a)
else:
    X = (2 * omega / n_index) / (a ** (-2 / n_index) - b ** (-2 / n_index))
    k = mu / (X * b ** (-2 / n_index)) ** (n_index - 1)
    fluid = (f"{{density: 1000.0, sound_speed: 0.5, rheology: {{consistency: {k:.9g}, "
             f"flow_index: {n_index:g}, max_viscosity: 5.0}}}}")
    exact = -2 * math.pi * k * X ** n_index
print(f"exact torque on the turning circle: {exact:.6g} N m/m")
n = math.ceil((b + 4 * dp) / dp)
with open(os.path.join(out, "ring.csv"), "w") as f:
    for i in range(-n, n):
        for j in range(-n, n):
            x, y = (i + 0.5) * dp, (j + 0.5) * dp
            if b + 0.5 * dp - 1e-12 <= math.hypot(x, y) < b + 3.5 * dp:
                f.write(f"{x:.9g},{y:.9g}\n")
L = n * dp
for name, circle, ring in (("turning_circle", "motion: prescribed, angular_velocity: 2.0", "motion: fixed"),
                           ("turning_ring", "motion: free", "motion: prescribed, angular_velocity: 2.0")):
    with open(os.path.join(out, name + ".yaml"), "w") as f:
        f.write(f"""name: couette_{name}
dimensions: 2
domain: {{min: [{-L:.9g}, {-L:.9g}], max: [{L:.9g}, {L:.9g}], periodic: [true, true]}}
fluid: {fluid}
numerics: {{dp: {dp}, viscosity: laminar, walls: mdbc, density_diffusion: 0.1, cfl: 0.2, precision: float32}}
run: {{end_time: 0.1, output_interval: 0.05, body_interval: 0.002}}
geometry:
  - fluid_block: {{min: [{-L:.9g}, {-L:.9g}], max: [{L:.9g}, {L:.9g}]}}
solids:
  - {{shape: circle, diameter: 0.004, centre: [0.0, 0.0], density: 1000.0, {circle}}}
  - {{shape: cluster, file: ring.csv, centre: [0.0, 0.0], density: 1000.0, {ring}}}
""")
