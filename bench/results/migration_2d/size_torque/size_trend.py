#!/usr/bin/env python3
"""The equilibrium distance from the centreline against the circle's size d/D (README.md one
folder up, "Size after both fixes"): every run made with the torque and shifting fixes at
Re = 350 in the 2D channel (D = 40 mm, dp = 0.7 mm, flow rate held), each averaged over its own
last seconds, against the published values.

usage (from the repository root):
  /usr/bin/python3 bench/results/migration_2d/size_torque/size_trend.py

Reads the thinned TAG_bodies.csv files of the folders named in RUNS (a missing one is skipped
with a line saying so), prints a markdown table, and writes size_trend.csv and size_trend.png
here. Needs numpy and matplotlib (Debian's)."""
import csv
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

R, DP = 0.02, 0.0007
HERE = os.path.dirname(os.path.abspath(__file__))
STUDY = os.path.dirname(HERE)
sys.path.insert(0, os.path.dirname(os.path.dirname(STUDY)))   # bench/
from window_stats import columns, window_stats   # noqa: E402

# (d/D, box length in D, folder under migration_2d/, tag, seconds averaged at the run's end)
RUNS = [
    (0.10, 1.75, "d4_torque", "n050", 10), (0.10, 1.75, "d4_torque", "n025", 10),
    (0.10, 1.75, "d4_torque", "p010", 10), (0.10, 1.75, "d4_torque", "p025", 10),
    (0.10, 1.75, "d4_torque", "p050", 10),
    (0.10, 3.5, "size_torque", "d4_L3.5D_n050", 10),
    (0.15, 1.75, "size_torque", "d6_n050", 10),
    (0.20, 1.75, "size_torque", "d8_n050", 10),
    (0.25, 1.75, "d10_torque", "n050", 5), (0.25, 1.75, "d10_torque", "n010", 5),
    (0.25, 1.75, "d10_torque", "p010", 5), (0.25, 1.75, "d10_torque", "p050", 5),
    (0.25, 3.5, "long_box", "L3.5D_torque_20s", 10),
    (0.25, 3.5, "size_torque", "d10_L3.5D_p010", 10),
]
POINT_PARTICLE = 0.6     # small particles, low Re (Segre & Silberberg 1962; Ho & Leal 1974)
PAN_GLOWINSKI = (0.25, 0.45)   # free circle, d/W = 0.25, channel Re ~ 12 (Pan & Glowinski 2002)


def last_seconds(path, seconds):
    """run end, release r/R, and mean, std and drift of r/R over the run's last seconds"""
    t, y = columns(path, "t_s", "y_m")
    mean, std, drift, _ = window_stats(t, y / R, t[-1] - seconds, t[-1])
    return t[-1], y[0] / R, mean, std, drift


def main():
    table = []
    for size, box, folder, tag, seconds in RUNS:
        path = os.path.join(STUDY, folder, tag + "_bodies.csv")
        if not os.path.exists(path):
            print(f"(skipped: {os.path.relpath(path, STUDY)} not there)")
            continue
        end, start, mean, std, drift = last_seconds(path, seconds)
        table.append((size, box, folder, tag, start, end, seconds, mean, std, drift))
    print("| d/D | d / dp | box | run | released at | run length | mean r/R over its last s (std) | drift [R/s] |")
    print("|---|---|---|---|---|---|---|---|")
    for size, box, folder, tag, start, end, seconds, mean, std, drift in table:
        print(f"| {size:g} | {size * 2 * R / DP:.1f} | {box:g} D | {folder}/{tag} | {start:+.3f} | "
              f"{end:.0f} s | {mean:+.3f} ({std:.3f}), last {seconds} s | {drift:+.4f} |")
    groups = {}
    for row in table:
        groups.setdefault((row[0], row[1]), []).append(abs(row[7]))
    print("\n| d/D | box | releases | mean \\|r/R\\| | spread [R] | spread [dp] |")
    print("|---|---|---|---|---|---|")
    for (size, box), v in sorted(groups.items()):
        print(f"| {size:g} | {box:g} D | {len(v)} | {np.mean(v):.3f} | {max(v) - min(v):.4f} | "
              f"{(max(v) - min(v)) * R / DP:.2f} |")
    with open(os.path.join(HERE, "size_trend.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["d_over_D", "box_over_D", "folder", "tag", "released_r_over_R", "run_end_s",
                    "window_s", "mean_r_over_R", "std_r_over_R", "drift_R_per_s"])
        for row in table:
            w.writerow([f"{row[0]:g}", f"{row[1]:g}", row[2], row[3], f"{row[4]:.4f}",
                        f"{row[5]:.2f}", row[6], f"{row[7]:.5f}", f"{row[8]:.5f}", f"{row[9]:.5f}"])
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    for box, marker, colour in ((1.75, "o", "C0"), (3.5, "s", "C3")):
        rows = [r for r in table if r[1] == box]
        if rows:
            ax.errorbar([r[0] + (0.002 if box > 2 else 0) for r in rows], [abs(r[7]) for r in rows],
                        yerr=[r[8] for r in rows], fmt=marker, color=colour, mfc="none",
                        label=f"sluice, {box:g} D periodic box (each release)")
    ax.axhline(POINT_PARTICLE, color="k", ls=":", lw=0.8)
    ax.text(0.03, POINT_PARTICLE + 0.01, "point particle, low Re (~0.6)", fontsize=8)
    ax.plot(*PAN_GLOWINSKI, "k*", ms=10, label="Pan & Glowinski 2002 (channel Re ~ 12)")
    ax.set_xlim(0.0, 0.3)
    ax.set_ylim(0.0, 0.7)
    ax.set_xlabel("d / D")
    ax.set_ylabel("|r/R| at equilibrium")
    ax.set_title("Neutrally buoyant circle, 2D channel, Re = 350, dp = 0.7 mm")
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "size_trend.png"), dpi=110)


if __name__ == "__main__":
    main()
