"""cylinder_drag.py: K = D / (mu U) of a finished cylinder-array run against (1 - c) K_SA.

usage: /usr/bin/python3 bench/results/kernel_correction/cylinder_drag.py RUN [RUN ...]

The scenes are cylinder_array_32dp_{pair,true}.yaml here: the fixed cylinder array of
tests/test_bodies.c (test_fixed_cylinder_array) at 80 particles a side (d = 32 dp). D is the
body's last fx_N in RUN/bodies.csv, and U the superficial velocity sum(vx) dp^2 / L^2 over the
fluid in the last snapshot (t = 1 s). Needs numpy and h5py (Debian's).
"""
import csv, glob, math, sys
import h5py
L, a, dp, rho, nu = 0.1, 0.02, 0.00125, 1000.0, 0.01
c = math.pi * a * a / (L * L)
K_sa = 4 * math.pi / (-0.5 * math.log(c) - 0.738 + c - 0.887 * c * c + 2.038 * c ** 3)
K_ref = (1 - c) * K_sa
for run in sys.argv[1:]:
    snap = sorted(glob.glob(run + "/snap_*.h5"))[-1]
    with h5py.File(snap, "r") as f:
        kind, vx = f["kind"][:], f["vx"][:]
    U = vx[kind == 0].astype(float).sum() * dp * dp / (L * L)
    rows = list(csv.DictReader(open(run + "/bodies.csv")))
    D = float(rows[-1]["fx_N"])
    K = D / (rho * nu * U)
    print("%s: t = %s s, U = %.5g m/s, K = %.3f against (1 - c) K_SA = %.3f: %+.2f %%"
          % (run, rows[-1]["t_s"], U, K, K_ref, 100 * (K / K_ref - 1)))
