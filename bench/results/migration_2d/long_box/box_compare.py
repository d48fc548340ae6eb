#!/usr/bin/env python3
"""Compares the first seconds of one d/D = 0.25 circle in periodic boxes of different lengths
(bench/results/migration_2d/README.md, "Box length"): spin w_z, and the fluid force on the
circle with its rms over 0.5 s windows to 3 s, from each run's bodies.csv. Writes
box_compare.csv and box_compare.png here.
usage: box_compare.py [--out NAME] LABEL=RUN [LABEL=RUN ...]   (RUN: a run folder or a
bodies.csv; NAME, default box_compare, names the .csv and .png)"""
import csv
import os
import sys

import labelled_runs
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def rows(run):
    path = run if run.endswith(".csv") else os.path.join(run, "bodies.csv")
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


WINDOWS = ((0.5, 1.0), (1.0, 1.5), (1.5, 2.0), (2.0, 2.5), (2.5, 3.0))


def window_rms(r, lo, hi):
    """rms of |fluid force| over lo < t <= hi; nan where the run does not cover the window"""
    part = [x for x in r if lo < x["t_s"] <= hi + 1e-9]
    if not part or r[-1]["t_s"] < hi - 1e-9:
        return float("nan")
    return (sum(x["fx_N"] ** 2 + x["fy_N"] ** 2 for x in part) / len(part)) ** 0.5


def main(argv):
    name, runs = labelled_runs.parse(argv, "box_compare", __doc__)
    here = os.path.dirname(os.path.abspath(__file__))
    fig, (ax_w, ax_f) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    out = []
    for label, run in runs:
        r = rows(run)
        t = [x["t_s"] for x in r]
        w = [x["wz_rad_s"] for x in r]
        f = [(x["fx_N"] ** 2 + x["fy_N"] ** 2) ** 0.5 for x in r]
        ax_w.plot(t, w, label=label)
        ax_f.plot(t, f, label=label)
        rms = [window_rms(r, lo, hi) for lo, hi in WINDOWS]
        out.append((label, run, r[-1]["t_s"], r[-1]["wz_rad_s"], rms))
        print(f"{label}: w_z = {r[-1]['wz_rad_s']:.3f} rad/s at t = {r[-1]['t_s']:.2f} s, "
              "rms |f| [N/m] over " + ", ".join(f"{lo}-{hi} s {v:.2e}"
                                                 for (lo, hi), v in zip(WINDOWS, rms)))
    ax_w.set_ylabel("w_z (rad/s)")
    ax_f.set_ylabel("|fluid force| (N/m)")
    ax_f.set_xlabel("t (s)")
    ax_w.legend()
    ax_f.set_yscale("log")
    ax_w.set_title("d/D = 0.25 circle released at r/R = -0.5, 14 dp, held flow rate")
    fig.tight_layout()
    fig.savefig(os.path.join(here, name + ".png"), dpi=120)
    with open(os.path.join(here, name + ".csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["label", "run", "t_end_s", "wz_end_rad_s"] +
                   [f"rms_force_{lo}_to_{hi}s_N_m" for lo, hi in WINDOWS])
        for row in out:
            w.writerow([row[0], row[1], f"{row[2]:.4f}", f"{row[3]:.4f}"] +
                       [f"{v:.3e}" for v in row[4]])


if __name__ == "__main__":
    main(sys.argv)
