#!/usr/bin/python3
"""Error against wall time and against particle-steps for bench/channel_convergence.csv: one row
of two panels per case, one line per (backend, kernel, precision), the case's Pareto front (no
run of that case both cheaper and more accurate) circled."""
import csv
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def pareto(points):
    """indices of the points not dominated in (cost, error)"""
    keep = []
    for i, (c, e) in enumerate(points):
        if not any((c2 <= c and e2 <= e) and (c2, e2) != (c, e) for c2, e2 in points):
            keep.append(i)
    return keep


def config(r):
    return (r["backend"], r.get("kernel", "wendland"), r.get("precision", "float32"))


def panel(ax, rows, cost, xlabel, title):
    front = []
    for group in sorted({config(r) for r in rows}):
        rs = [r for r in rows if config(r) == group]
        x = [cost(r) for r in rs]
        y = [float(r["l2_hbp"]) for r in rs]
        ax.loglog(x, y, "o-", label=", ".join(group))
        for xi, yi, r in zip(x, y, rs):
            ax.annotate(r["across"], (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=7)
        front.extend(zip(x, y))
    for i in pareto(front):
        ax.plot(*front[i], "o", ms=12, mfc="none", mec="k")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("L2 relative error of the steady profile")
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)


def main(src, dst):
    rows = list(csv.DictReader(open(src)))
    cases = list(dict.fromkeys(r["case"] for r in rows))
    fig, axes = plt.subplots(len(cases), 2, figsize=(12, 4.5 * len(cases)), squeeze=False)
    for k, case in enumerate(cases):
        rs = [r for r in rows if r["case"] == case]
        panel(axes[k][0], rs, lambda r: float(r["wall_s"]), "wall time [s]",
              f"{case}: error against wall time (circled: Pareto front)")
        panel(axes[k][1], rs, lambda r: float(r["particles"]) * float(r["steps"]),
              "particle-steps", f"{case}: error against work (labels: particles across)")
    fig.tight_layout()
    fig.savefig(dst, dpi=110)
    print(f"wrote {dst}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
