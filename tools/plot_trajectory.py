#!/usr/bin/python3
"""plot_trajectory.py: plot the body trajectories written by `sluice analyze trajectory`.

usage: plot_trajectory.py TRAJECTORY_CSV OUT_PNG [--geometry channel|pipe|none] [--from T]
                          [--band B] [--title TEXT]

Left: r/R against x/D, one line per body (the thesis's figure 5.5). Right: r/R against t, with
each body's equilibrium band (mean r/R over t >= FROM, plus and minus B) shaded and the window
start marked. Pipe: the Segre-Silberberg r/R ~ 0.6 as a dotted reference line. Geometry none
(no channel or pipe in the scene): y against x and y against t. Writes the PNG atomically
(temporary file in the same folder, then rename). Needs matplotlib (Debian: python3-matplotlib
under /usr/bin/python3). See docs/analysis.md.
"""
import argparse
import csv
import math
import os
import sys


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_trajectory(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    need = ["t_s", "body", "x_m", "y_m", "x_over_D", "r_over_R"]
    if not rows:
        raise ValueError(f"{path}: no rows")
    missing = [k for k in need if k not in rows[0]]
    if missing:
        raise ValueError(f"{path}: missing columns {', '.join(missing)}")
    bodies = {}
    for r in rows:
        bodies.setdefault(int(r["body"]), []).append(r)
    return bodies


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--geometry", choices=["channel", "pipe", "none"], default="channel")
    ap.add_argument("--from", dest="t_from", type=float, default=None)
    ap.add_argument("--band", type=float, default=0.02)
    ap.add_argument("--title", default=None)
    a = ap.parse_args()

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        sys.exit(f"plot_trajectory.py: matplotlib is not available to {sys.executable}: {e}")

    try:
        bodies = read_trajectory(a.csv)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_trajectory.py: {e}")

    radial = a.geometry != "none"
    fig, (ax0, ax1) = plt.subplots(1, 2, figsize=(11.0, 4.6), dpi=120)
    colours = plt.rcParams["axes.prop_cycle"].by_key().get("color", ["C0"])
    labelled = len(bodies) <= 12
    for k, (b, rows) in enumerate(sorted(bodies.items())):
        col = colours[k % len(colours)]
        t = [number(r["t_s"]) for r in rows]
        if radial:
            xs = [number(r["x_over_D"]) for r in rows]
            ys = [number(r["r_over_R"]) for r in rows]
        else:
            xs = [number(r["x_m"]) for r in rows]
            ys = [number(r["y_m"]) for r in rows]
        lab = f"body {b}" if labelled else None
        ax0.plot(xs, ys, "-", color=col, lw=1.2, label=lab)
        ax1.plot(t, ys, "-", color=col, lw=1.2, label=lab)
        if radial and a.t_from is not None:
            win = [y for ti, y in zip(t, ys) if ti >= a.t_from and math.isfinite(y)]
            if win:
                eq = sum(win) / len(win)
                ax1.axhspan(eq - a.band, eq + a.band, color=col, alpha=0.18, lw=0)
                ax1.axhline(eq, color=col, lw=0.8, ls="--")
    if a.t_from is not None:
        ax1.axvline(a.t_from, color="grey", lw=0.8, ls=":", label="window start" if labelled else None)
    if radial:
        lim = (0.0, 1.0) if a.geometry == "pipe" else (-1.0, 1.0)
        for ax in (ax0, ax1):
            ax.set_ylim(*lim)
            if a.geometry == "pipe":
                ax.axhline(0.6, color="k", lw=0.8, ls=":")
        if a.geometry == "pipe":
            ax0.text(0.01, 0.61, "Segre-Silberberg r/R ~ 0.6", transform=ax0.get_yaxis_transform(),
                     fontsize=7, va="bottom")
        ylab = "r / R  [-]" + ("  (signed: > 0 above the centreline)" if a.geometry == "channel" else "")
        ax0.set_xlabel("x / D  [-]  (distance travelled over the diameter)")
        ax0.set_ylabel(ylab)
        ax1.set_ylabel(ylab)
        ax1.set_title(f"shaded: equilibrium (mean over t >= window start) +- {a.band:g}", fontsize=8)
    else:
        ax0.set_xlabel("x  [m]")
        ax0.set_ylabel("y  [m]")
        ax1.set_ylabel("y  [m]")
    ax1.set_xlabel("t  [s]")
    for ax in (ax0, ax1):
        ax.grid(True, alpha=0.3)
    if labelled:
        ax1.legend(fontsize=7, loc="best")
    if a.title:
        fig.suptitle(a.title, fontsize=10)
    fig.tight_layout()

    out_dir = os.path.dirname(os.path.abspath(a.png))
    tmp = os.path.join(out_dir, "." + os.path.basename(a.png) + ".tmp")
    try:
        fig.savefig(tmp, format="png")
        os.replace(tmp, a.png)
    except OSError as e:
        try:
            os.unlink(tmp)
        except OSError:
            pass
        sys.exit(f"plot_trajectory.py: {a.png}: cannot write: {e}")


if __name__ == "__main__":
    main()
