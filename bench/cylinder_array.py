#!/usr/bin/python3
"""Drag of a fixed cylinder in a periodic square array (Stokes flow), against resolution.

Usage: bench/cylinder_array.py [--sluice build/sluice] [--cells 20 40 80]
                               [--walls dbc mdbc] [--out DIR] [--backend c]

The set-up of tests/test_bodies.c (test_fixed_cylinder_array): a fixed circle of radius
a = 0.02 m in a fully periodic cell L = 0.1 m (area fraction c = pi a^2 / L^2 = 0.1257), the
liquid (rho 1000, nu 0.01 m^2/s) driven by a body force f = 0.35 m/s^2, Re = U a / nu ~ 0.03.
After 1 s (steady) the fluid force on the body D (RUN/bodies.csv) and the superficial velocity
U (cell average of vx over the last snapshot, the solid counting zero) give K = D / (mu U),
compared with (1 - c) K_SA, K_SA = 4 pi / (-ln(c)/2 - 0.738 + c - 0.887 c^2 + 2.038 c^3)
(Hasimoto 1959; Sangani & Acrivos 1982); the factor (1 - c) because the body force acts on
the liquid only. numerics.walls = dbc: the body particles show the liquid their rigid velocity;
mdbc: the mirrored no-slip velocity of their ghost nodes (kernels/mdbc.h). Writes
DIR/cylinder_array.csv and DIR/cylinder_array.png (error against d/dp); the runs are removed.
"""
import argparse, csv, math, os, shutil, subprocess, sys, time
import h5py
import numpy as np

L, A, NU, RHO, F = 0.1, 0.02, 0.01, 1000.0, 0.35

SCENE = """dimensions: 2
domain: {{min: [0.0, 0.0], max: [{L}, {L}], periodic: [true, true]}}
fluid: {{density: {rho}, viscosity: {nu}, sound_speed: 2.0}}
forces: {{body_force: [{f}, 0.0]}}
numerics: {{dp: {dp!r}, viscosity: laminar, density_diffusion: 0.1, cfl: 0.2, walls: {walls}}}
run: {{end_time: 1.0, output_interval: 0.5, body_interval: 0.1, density_tolerance: 0.05}}
geometry:
  - fluid_block: {{min: [0.0, 0.0], max: [{L}, {L}]}}
solids:
  - {{shape: circle, centre: [{h}, {h}], diameter: {d}, density: 1000, motion: fixed}}
"""


def k_reference():
    c = math.pi * A * A / (L * L)
    k_sa = 4 * math.pi / (-0.5 * math.log(c) - 0.738 + c - 0.887 * c * c + 2.038 * c ** 3)
    return c, k_sa, (1 - c) * k_sa


def run_one(sluice, cells, out, backend, walls):
    dp = L / cells
    name = "array_%s_%d" % (walls, cells)
    scene = os.path.join(out, name + ".yaml")
    with open(scene, "w") as fh:
        fh.write(SCENE.format(L=L, rho=RHO, nu=NU, f=F, dp=dp, h=L / 2, d=2 * A, walls=walls))
    run = os.path.join(out, name)
    t0 = time.time()
    subprocess.run([sluice, "run", scene, "--out", run, "--force", "--quiet", "--backend", backend],
                   check=True)
    wall = time.time() - t0
    rows = list(csv.DictReader(open(os.path.join(run, "bodies.csv"))))
    D = float(rows[-1]["fx_N"])
    snaps = sorted(p for p in os.listdir(run) if p.startswith("snap_") and p.endswith(".h5"))
    with h5py.File(os.path.join(run, snaps[-1]), "r") as h:
        kind = h["kind"][...]
        vx = h["vx"][...] if "vx" in h else h["velocity"][...][:, 0]
    U = float(np.sum(vx[kind == 0]) * dp * dp / (L * L))
    return dp, D, U, wall


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sluice", default="build/sluice")
    ap.add_argument("--cells", type=int, nargs="+", default=[20, 40, 80])
    ap.add_argument("--walls", nargs="+", default=["dbc", "mdbc"], choices=["dbc", "mdbc"])
    ap.add_argument("--out", default="bench/results/cylinder_array")
    ap.add_argument("--backend", default="c")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    c, k_sa, k_ref = k_reference()
    res = {}
    for walls in a.walls:
        res[walls] = []
        for n in a.cells:
            dp, D, U, wall = run_one(a.sluice, n, a.out, a.backend, walls)
            K = D / (RHO * NU * U)
            res[walls].append((n, 2 * A / dp, K, K / k_ref - 1, U * A / NU, wall))
            print("%-4s d = %4.0f dp: K = %.4f, (1 - c) K_SA = %.4f, error %+.2f %%, Re %.3f, %.0f s"
                  % (walls, 2 * A / dp, K, k_ref, 100 * (K / k_ref - 1), U * A / NU, wall), flush=True)
        r = res[walls]
        for k in range(1, len(r)):
            print("%-4s order between d = %g and %g dp: %.2f" % (walls, r[k - 1][1], r[k][1],
                  math.log(abs(r[k - 1][3]) / abs(r[k][3])) / math.log(r[k][1] / r[k - 1][1])))
    with open(os.path.join(a.out, "cylinder_array.csv"), "w") as fh:
        fh.write("walls,cells_per_side,d_over_dp,K,K_ref,rel_error,Re,wall_s\n")
        for walls, r in res.items():
            for n, ddp, K, e, re, w in r:
                fh.write("%s,%d,%g,%.6g,%.6g,%.6g,%.4g,%.1f\n" % (walls, n, ddp, K, k_ref, e, re, w))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for walls, r in res.items():
        x = [q[1] for q in r]
        ax.loglog(x, [abs(q[3]) for q in r], "o-",
                  label="%s: %s" % (walls, "rigid body velocity" if walls == "dbc" else "mirrored no-slip"))
    x = [q[1] for q in next(iter(res.values()))]
    e0 = abs(next(iter(res.values()))[0][3])
    ax.loglog(x, [e0 * x[0] / xi for xi in x], "k--", lw=0.8, label="first order")
    ax.axhline(0.05, color="grey", lw=0.8, ls=":", label="5 %")
    ax.set_xlabel("d / dp")
    ax.set_ylabel("|K / K_ref - 1|")
    ax.set_title("fixed cylinder, square array c = %.3f (Sangani-Acrivos)" % c, fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "cylinder_array.png"), dpi=120)
    for walls in a.walls:
        for n in a.cells:
            shutil.rmtree(os.path.join(a.out, "array_%s_%d" % (walls, n)), ignore_errors=True)
            os.remove(os.path.join(a.out, "array_%s_%d.yaml" % (walls, n)))
    print("wrote %s/cylinder_array.csv and .png" % a.out)


if __name__ == "__main__":
    sys.exit(main())
