#!/usr/bin/python3
"""migration_summary.py: one table and one figure over the runs of bench/migration.sh.

usage: migration_summary.py OUT_DIR [--from-fraction F | --window T0 T1] [--band B]

Reads OUT_DIR/*/trajectory.csv (written by `sluice analyze trajectory`) and
OUT_DIR/scenes/TAG.yaml (dp and the release position), and writes
  OUT_DIR/migration_summary.csv  per run: release r/R, equilibrium r/R (mean over the last
                                  F of the run, default 1/3, or over T0 <= t <= T1, the same
                                  window for every run, which must reach T1), its std, the
                                  drift (slope of r/R against t over that window, per s), the
                                  settling time (up to the window's end) in a band B about it,
                                  the final x/D;
  OUT_DIR/migration_summary.txt  the same plus the spread of |r/R_eq| between the runs in R and
                                  in particle spacings, and the side (above/below) of each;
  OUT_DIR/migration_summary.png  r/R against x/D and against t, all runs, with the equilibria.
Needs numpy and matplotlib (Debian's, under /usr/bin/python3).
"""
import argparse
import csv
import glob
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from window_stats import in_window, window_stats   # noqa: E402


def read_run(run_dir):
    path = os.path.join(run_dir, "trajectory.csv")
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["body"] == "0"]
    if not rows:
        raise ValueError(f"{path}: no rows for body 0")
    col = lambda k: np.array([float(r[k]) for r in rows])
    return col("t_s"), col("x_over_D"), col("r_over_R")


def scene_value(scene_text, pattern, what, path):
    m = re.search(pattern, scene_text, re.M)
    if not m:
        raise ValueError(f"{path}: no {what}")
    return float(m.group(1))


def settle_time(t, r, eq, band):
    outside = np.nonzero(np.abs(r - eq) > band)[0]
    if len(outside) == 0:
        return t[0]
    last = outside[-1]
    return t[last + 1] if last + 1 < len(t) else math.nan


def window_of(t, frac, window, tag):
    """(t0, t1) of the equilibrium window of one run"""
    if window is None:
        return t[-1] * (1.0 - frac), t[-1]
    t0, t1 = window
    if t[-1] < t1 - 1e-6:
        raise ValueError(f"run {tag} ends at t = {t[-1]:g} s, before the window's end {t1:g} s "
                         "(resume it further, or choose another --window)")
    return t0, t1


def summarise(out, frac, window, band):
    runs = []
    for traj in sorted(glob.glob(os.path.join(out, "*", "trajectory.csv"))):
        run_dir = os.path.dirname(traj)
        tag = os.path.basename(run_dir)
        scene_path = os.path.join(out, "scenes", tag + ".yaml")
        text = open(scene_path).read()
        dp = scene_value(text, r"^\s+dp:\s*([0-9.eE+-]+)", "numerics.dp", scene_path)
        if re.search(r"semi_axes:", text):   # an ellipse: the diameter of the circle of its area
            m = re.search(r"semi_axes:\s*\[([0-9.eE+-]+),\s*([0-9.eE+-]+)\]", text)
            d = 2.0 * math.sqrt(float(m.group(1)) * float(m.group(2)))
        else:
            d = scene_value(text, r"diameter:\s*([0-9.eE+-]+)", "solid diameter", scene_path)
        t, xd, r = read_run(run_dir)
        t0, t1 = window_of(t, frac, window, tag)
        eq, std, slope, count = window_stats(t, r, t0, t1)
        if count == 0:
            raise ValueError(f"run {tag}: no trajectory rows in {t0:g} <= t <= {t1:g} s")
        upto = in_window(t, -math.inf, t1)
        runs.append(dict(tag=tag, release=float(r[0]), eq=eq, std=std,
                         drift=slope, settle=settle_time(t[upto], r[upto], eq, band),
                         t0=float(t0), t1=float(t1), t_end=float(t[-1]),
                         xd_end=float(xd[-1]), dp=dp, d=d, t=t, xd=xd, r=r))
    if not runs:
        raise ValueError(f"{out}: no */trajectory.csv (run bench/migration.sh first)")
    return sorted(runs, key=lambda q: q["release"])


def window_text(frac, window):
    if window is None:
        return f"the last {frac:.0%} of each run"
    return f"{window[0]:g} <= t <= {window[1]:g} s"


def write_tables(out, runs, frac, window, band):
    keys = ["tag", "release", "eq", "std", "drift", "settle", "t_end", "xd_end", "dp", "d"]
    names = ["run", "release_r_over_R", "equilibrium_r_over_R", "std_r_over_R",
             "drift_per_s", "settling_time_s", "t_end_s", "x_over_D_end", "dp_m", "d_m"]
    tmp = os.path.join(out, ".migration_summary.csv.tmp")
    with open(tmp, "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(names)
        for q in runs:
            wr.writerow([q[k] if isinstance(q[k], str) else f"{q[k]:.6g}" for k in keys])
    os.replace(tmp, os.path.join(out, "migration_summary.csv"))

    R = 0.02
    eqs = np.array([abs(q["eq"]) for q in runs])
    spread = float(eqs.max() - eqs.min())
    dp = runs[0]["dp"]
    lines = [f"migration summary over {len(runs)} runs in {out}",
             f"equilibrium: mean r/R over {window_text(frac, window)}; settling: band {band}",
             "run    release  equilibrium  std     drift/s   settled(s)  x/D end"]
    for q in runs:
        lines.append(f"{q['tag']:6s} {q['release']:+.3f}   {q['eq']:+.4f}      {q['std']:.4f}  "
                     f"{q['drift']:+.2e}  {q['settle']:9.2f}  {q['xd_end']:.1f}")
    lines.append(f"mean |r/R_eq| {eqs.mean():.4f}; spread max-min {spread:.4f} R = "
                 f"{spread * R / dp:.2f} dp (dp = {dp * 1e3:g} mm, d = {runs[0]['d'] / dp:.1f} dp)")
    above = [abs(q["eq"]) for q in runs if q["release"] > 0]
    below = [abs(q["eq"]) for q in runs if q["release"] < 0]
    if above and below:
        lines.append(f"symmetry: mean |r/R_eq| above {np.mean(above):.4f}, below "
                     f"{np.mean(below):.4f}, difference {np.mean(above) - np.mean(below):+.4f}")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "migration_summary.txt"), "w") as f:
        f.write(text)
    sys.stdout.write(text)


def plot(out, runs, frac, window):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for q in runs:
        line, = a.plot(q["xd"], q["r"], lw=1, label=f"released {q['release']:+.2f}")
        b.plot(q["t"], q["r"], lw=1, color=line.get_color())
        b.hlines(q["eq"], q["t0"], q["t1"], color=line.get_color(), lw=2.5)
    eq = np.mean([abs(q["eq"]) for q in runs])
    for ax in (a, b):
        for s in (1, -1):
            ax.axhline(s * eq, color="k", ls=":", lw=0.8)
        ax.set_ylim(-1, 1)
        ax.set_ylabel("r/R")
        ax.grid(alpha=0.3)
    a.set_xlabel("x/D")
    b.set_xlabel("t (s)")
    a.legend(fontsize=8, loc="lower right")
    a.set_title(f"r/R against x/D (dotted: mean |r/R_eq| = {eq:.3f})", fontsize=9)
    b.set_title(f"r/R against t (bars: mean over {window_text(frac, window)})", fontsize=9)
    fig.tight_layout()
    tmp = os.path.join(out, ".migration_summary.png.tmp.png")
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, os.path.join(out, "migration_summary.png"))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--from-fraction", type=float, default=1.0 / 3.0)
    ap.add_argument("--window", type=float, nargs=2, metavar=("T0", "T1"))
    ap.add_argument("--band", type=float, default=0.02)
    a = ap.parse_args()
    if a.window is not None and not a.window[0] < a.window[1]:
        ap.error(f"--window {a.window[0]:g} {a.window[1]:g}: T0 must be below T1")
    try:
        runs = summarise(a.out, a.from_fraction, a.window, a.band)
        write_tables(a.out, runs, a.from_fraction, a.window, a.band)
        plot(a.out, runs, a.from_fraction, a.window)
    except (OSError, ValueError) as e:
        print(f"migration_summary.py: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
