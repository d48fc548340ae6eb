#!/usr/bin/python3
"""Error against wall time and against particle-steps for bench/channel_convergence.csv,
one line per (case, backend, kernel, precision), each case's Pareto front (no run of that case both cheaper and
more accurate) circled."""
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


def main(src, dst):
    rows = list(csv.DictReader(open(src)))
    fig, axes = plt.subplots(1, 2, figsize=(12, 6))
    def config(r):
        return (r["case"], r["backend"], r.get("kernel", "wendland"), r.get("precision", "float32"))
    groups = sorted({config(r) for r in rows})
    for ax, xkey, xlabel in ((axes[0], "wall_s", "wall time [s]"),
                             (axes[1], None, "particle-steps")):
        per_case = {}
        for group in groups:
            case, backend, kernel, precision = group
            rs = [r for r in rows if config(r) == group]
            x = [float(r["wall_s"]) if xkey else float(r["particles"]) * float(r["steps"]) for r in rs]
            y = [float(r["l2_hbp"]) for r in rs]
            ax.loglog(x, y, "o-", label=f"{case}, {backend}, {kernel}, {precision}")
            for xi, yi, r in zip(x, y, rs):
                ax.annotate(r["across"], (xi, yi), textcoords="offset points", xytext=(4, 4), fontsize=7)
            per_case.setdefault(case, []).extend(zip(x, y))
        for pts in per_case.values():      # the front of each case, over its backends
            for i in pareto(pts):
                ax.plot(*pts[i], "o", ms=12, mfc="none", mec="k")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("L2 relative error of the steady profile")
        ax.grid(True, which="both", alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8)
    axes[0].set_title("error against wall time (circled: Pareto front)")
    axes[1].set_title("error against work (labels: particles across)")
    fig.tight_layout(rect=(0, 0.14, 1, 1))
    fig.savefig(dst, dpi=120)
    print(f"wrote {dst}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
