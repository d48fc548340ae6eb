#!/usr/bin/python3
"""Q(t) / Q_ref of bench/base_flow.sh runs on one plot, against the steady reference 1.

Usage: bench/plot_base_flow.py OUT.png LABEL=RUN/base_flow.csv [LABEL=CSV ...]
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = [r for r in csv.DictReader(f)]
    return [float(r["t_s"]) + 0.5 for r in rows], [float(r["q_over_qref"]) for r in rows]


def main():
    if len(sys.argv) < 3 or any("=" not in a for a in sys.argv[2:]):
        sys.exit(__doc__.strip())
    fig, ax = plt.subplots(figsize=(7, 4.2))
    ax.axhline(1.0, color="k", lw=1, ls="--", label="steady Poiseuille (reference)")
    for arg in sys.argv[2:]:
        label, path = arg.rsplit("=", 1)
        t, q = read(path)
        ax.plot(t, q, marker=".", label=label)
    ax.set_xlabel("t [s] (centre of each one-second window)")
    ax.set_ylabel("Q / Q_ref")
    ax.set_title("Migration channel without a solid, Re = 350: flow rate from the steady start", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=120)
    print(f"plot_base_flow.py: {sys.argv[1]}")


if __name__ == "__main__":
    main()
