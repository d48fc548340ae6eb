#!/usr/bin/env python3
"""The tables and figure of "d/D = 0.25 at a held flow rate, after the shifting fix" (README.md
one folder up): the runs of d10_drive/ (made before the fix of 2026-12-24) against the same
releases rerun with it.

usage (from the repository root):
  /usr/bin/python3 bench/results/migration_2d/d10_fixed/fix_table.py [--here DIR] [--before DIR]
                                               [--window T0 T1 | --last S] [--re RE]
                                               [--labels OLD NEW] [--dp M]
                                               [--collect TAG=RUN ...]
--here and --before name the folders (under bench/results/migration_2d/) of the fixed runs and
of the runs before the fix: d10_fixed and d10_drive by default. --window sets the averaging
window (20-30 s by default; a run that does not reach T1 shows nan there); --last S averages
each run over its own last S seconds instead, whatever its length. A run without a TAG_drive.csv
was driven by a constant force; its force column reads Poiseuille's. --re sets the channel
Reynolds number the runs were driven at (350 by default; U = Re nu / D), which Poiseuille's force
and the shear rate of the spin column scale with. Both columns assume the Newtonian liquid.
--labels names the two sets of runs in the tables and the plot ("before" and "fixed" by
default; for a resolution study, say, "dp0.7mm dp0.5mm"), and --dp gives the particle spacing of
the runs here (0.0007 m by default), which the spread in spacings is counted in.

--collect first copies each RUN here with bench/collect_run.py (TAG_bodies.csv and TAG_drive.csv
thinned to one row per 0.1 s, and TAG.yaml). The releases are the TAG_bodies.csv files here, in
the order of their release position when the tag names one (n050 is -0.5, p010 is +0.1), the
others after them by name. Then, from the files here and in ../d10_drive/, prints the markdown tables (r/R at
times, mean, std and drift over the window; the drive's force over Poiseuille's 12 nu U / D^2;
the spin against half the local shear rate of the driven profile) and writes fix_table.csv and
fix_study.png. Needs numpy and matplotlib (Debian's)."""
import csv
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

R, NU = 0.02, 5.75e-6
def poiseuille_force(re_channel):   # 12 nu U / D^2 with U = Re nu / D
    return 12 * NU * (re_channel * NU / (2 * R)) / (2 * R) ** 2


F_POISEUILLE = poiseuille_force(350.0)   # --re resets it
TIMES = (2, 5, 10, 15, 20, 25, 30)
STUDY = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.dirname(os.path.dirname(STUDY)))   # bench/
from collect_run import collect   # noqa: E402
from window_stats import columns, in_window, window_stats   # noqa: E402


def release_order(tag):
    """n050 -> (0, -0.5), p010 -> (0, 0.1); any other tag after them by name."""
    if len(tag) == 4 and tag[0] in "np" and tag[1:].isdigit():
        return (0, (-1 if tag[0] == "n" else 1) * int(tag[1:]) / 100.0, tag)
    return (1, 0.0, tag)


def release_tags(folder):
    found = [f[:-len("_bodies.csv")] for f in os.listdir(folder) if f.endswith("_bodies.csv")]
    return sorted(found, key=release_order)


def at(t, v, when):
    return v[np.argmin(np.abs(t - when))] if t[-1] >= when - 0.05 else float("nan")


def run(folder, tag):
    t, y, w = columns(os.path.join(folder, tag + "_bodies.csv"), "t_s", "y_m", "wz_rad_s")
    drive = os.path.join(folder, tag + "_drive.csv")
    if os.path.exists(drive):
        td, f = columns(drive, "t_s", "body_force_x_m_s2")
    else:   # a run under a constant force: no drive.csv, the force is Poiseuille's
        td, f = t, np.full(len(t), F_POISEUILLE)
    return {"t": t, "r": y / R, "w": w, "td": td, "f": f / F_POISEUILLE}


def window(d, t0=20.0, t1=30.0):
    """mean, std and drift of r/R over t0-t1, and the spin against half the shear rate there"""
    mean, std, drift, count = window_stats(d["t"], d["r"], t0, t1)
    if d["t"][-1] < t1 - 0.05 or count < 2:
        return float("nan"), float("nan"), float("nan"), float("nan")
    # half the shear rate f |y| / nu of the profile that the drive's force f holds
    half_shear = d["f"][in_window(d["td"], t0, t1)].mean() * F_POISEUILLE * abs(mean) * R / NU / 2
    spin = window_stats(d["t"], d["w"], t0, t1)[0]
    # below the centreline the shear turns the circle clockwise (w < 0), above it anticlockwise
    return mean, std, drift, spin * np.sign(mean) / half_shear


def main(argv):
    global F_POISEUILLE
    args = argv[1:]
    here, before = os.path.join(STUDY, "d10_fixed"), os.path.join(STUDY, "d10_drive")
    t0, t1, last = 20.0, 30.0, None
    re_channel = 350.0
    old_label, new_label, dp = "before", "fixed", 0.0007
    while len(args) >= 2 and args[0] in ("--here", "--before", "--window", "--last", "--re",
                                         "--labels", "--dp"):
        if args[0] == "--dp":
            dp = float(args[1])
        elif args[0] == "--re":
            re_channel = float(args[1])
            F_POISEUILLE = poiseuille_force(re_channel)
        elif args[0] == "--here":
            here = os.path.join(STUDY, args[1])
            os.makedirs(here, exist_ok=True)
        elif args[0] == "--before":
            before = os.path.join(STUDY, args[1])
        elif args[0] == "--last":
            last = float(args[1])
        else:   # --window and --labels take two values
            if len(args) < 3:
                sys.exit(__doc__)
            if args[0] == "--labels":
                old_label, new_label = args[1], args[2]
            else:
                t0, t1 = float(args[1]), float(args[2])
            args = args[1:]
        args = args[2:]
    if args and args[0] == "--collect":
        for a in args[1:]:
            tag, src = a.split("=", 1)
            collect(here, tag, src, summary=False)
    elif args:
        sys.exit(__doc__)
    tags = release_tags(here)
    table = []
    def span(d):   # the averaging window of run d
        return (d["t"][-1] - last, d["t"][-1]) if last else (t0, t1)

    if last:
        ends = [run(f, k)["t"][-1] for k in tags for f in (before, here)
                if os.path.exists(os.path.join(f, k + "_bodies.csv"))]
        t1 = max(ends) if ends else t1
    times = TIMES + tuple(T for T in (40, 50, 60, 70, 80, 90) if T <= t1 + 0.05)
    win = f"each run's last {last:g} s" if last else f"{t0:g}-{t1:g} s"
    print("| release | run | " + " | ".join(f"{T} s" for T in times) +
          f" | mean {win} (std) | drift [R/s] | spin / half shear |")
    print("|---|---|" + "---|" * (len(times) + 3))
    def pairs(k):   # a release the before folder lacks has its fixed run alone
        return [(label, folder) for label, folder in ((old_label, before), (new_label, here))
                if os.path.exists(os.path.join(folder, k + "_bodies.csv"))]

    for k in tags:
        for label, folder in pairs(k):
            d = run(folder, k)
            mean, std, drift, spin = window(d, *span(d))
            table.append([k, label] + [at(d["t"], d["r"], T) for T in times] +
                         [mean, std, drift, spin] + [at(d["td"], d["f"], T) for T in times])
            print(f"| {k} | {label} | " + " | ".join(f"{at(d['t'], d['r'], T):+.3f}" for T in times) +
                  f" | {mean:+.3f} ({std:.3f}) | {drift:+.4f} | {spin:.2f} |")
    print("\ndrive force / Poiseuille's 12 nu U / D^2:")
    print("| release | run | " + " | ".join(f"{T} s" for T in times) + " |")
    print("|---|---|" + "---|" * len(times))
    for row in table:
        print(f"| {row[0]} | {row[1]} | " + " | ".join(f"{v:.3f}" for v in row[-len(times):]) + " |")
    new_means = [abs(row[2 + len(times)]) for row in table if row[1] == new_label
                 and np.isfinite(row[2 + len(times)])]
    if len(new_means) > 1:
        spread = max(new_means) - min(new_means)
        print(f"\n{new_label} runs: mean |r/R| over {win} {np.mean(new_means):.3f}, spread "
              f"{spread:.4f} R = {spread * R / dp:.2f} dp over {len(new_means)} runs")
    with open(os.path.join(here, "fix_table.csv"), "w", newline="") as f:
        w = csv.writer(f)
        tag = f"last_{last:g}s" if last else f"{t0:g}_{t1:g}s"
        w.writerow(["release", "run"] + [f"r_over_R_{T}s" for T in times] +
                   [f"mean_r_over_R_{tag}", f"std_{tag}", f"drift_R_per_s_{tag}",
                    f"spin_over_half_shear_{tag}"] + [f"force_over_poiseuille_{T}s" for T in times])
        for row in table:
            w.writerow(row[:2] + [f"{v:.5f}" for v in row[2:]])
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    for k in tags:
        for label, folder in pairs(k):
            style = "--" if label == old_label else "-"
            d = run(folder, k)
            ax[0].plot(d["t"], d["r"], style, label=f"{k} {label}")
            ax[1].plot(d["td"], d["f"], style, label=f"{k} {label}")
    for s in (1, -1):
        ax[0].axhline(s * 0.45, color="k", lw=0.8, ls=":")
    ax[0].text(0.5, 0.46, "Pan & Glowinski 2002 (Re ~ 12)", fontsize=8)
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("r/R")
    ax[0].set_title(f"Re = {re_channel:g}, {os.path.basename(here)} against {os.path.basename(before)}")
    ax[0].legend(fontsize=7, ncol=2)
    ax[1].axhline(1.0, color="k", lw=0.8, ls=":")
    ax[1].set_ylim(0.9, 1.3)   # the start-up pressure waves of the first 0.3 s lie above
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("drive force / Poiseuille's 12 nu U / D^2")
    ax[1].legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(here, "fix_study.png"), dpi=110)


if __name__ == "__main__":
    main(sys.argv)
