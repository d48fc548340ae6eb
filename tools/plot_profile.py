#!/usr/bin/python3
"""plot_profile.py: plot a velocity profile written by `sluice analyze profile`.

usage: plot_profile.py PROFILE_CSV OUT_PNG [--geometry pipe|pipe-semi|channel] [--title TEXT]

Simulated bin means as points; the closed-form reference (u_ref_m_s) as a line and the
regularised exact profile (u_hbp_m_s) as a dashed line where it differs. x: r/R (pipe; with
semi-annular bins the lower side is drawn at negative r/R) or y/h (channel); y: u [m/s].
Writes the PNG atomically (temporary file in the same folder, then rename). Needs matplotlib
(Debian: python3-matplotlib under /usr/bin/python3). See docs/analysis.md.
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


def read_profile(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    need = ["position_over_halfwidth", "u_sim_m_s", "u_ref_m_s", "u_hbp_m_s", "samples"]
    if not rows:
        raise ValueError(f"{path}: no rows")
    missing = [k for k in need if k not in rows[0]]
    if missing:
        raise ValueError(f"{path}: missing columns {', '.join(missing)}")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--geometry", choices=["pipe", "pipe-semi", "channel"], default=None)
    ap.add_argument("--title", default=None)
    a = ap.parse_args()

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        sys.exit(f"plot_profile.py: matplotlib is not available to {sys.executable}: {e}")

    try:
        rows = read_profile(a.csv)
    except (OSError, ValueError) as e:
        sys.exit(f"plot_profile.py: {e}")
    semi = "side" in rows[0]
    geom = a.geometry or ("pipe-semi" if semi else
                          "channel" if any(number(r["position_over_halfwidth"]) < 0 for r in rows)
                          else "pipe")

    def xs(r):
        x = number(r["position_over_halfwidth"])
        return -x if semi and r.get("side") == "lower" else x

    rows.sort(key=xs)
    x = [xs(r) for r in rows]
    sim = [number(r["u_sim_m_s"]) if int(r["samples"]) > 0 else math.nan for r in rows]
    ref = [number(r["u_ref_m_s"]) for r in rows]
    hbp = [number(r["u_hbp_m_s"]) for r in rows]

    # the reference lines end at the wall(s), where every model has u = 0 (no slip)
    walls = [-1.0, 1.0] if geom in ("channel", "pipe-semi") else [1.0]

    def with_walls(v):
        pts = sorted(list(zip(x, v)) + [(w, 0.0) for w in walls])
        return [p[0] for p in pts], [p[1] for p in pts]

    fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=120)
    if any(math.isfinite(v) for v in ref):
        ax.plot(*with_walls(ref), "-", color="k", lw=1.4, label="closed form (bin means, u = 0 at the wall)")
    if any(math.isfinite(v) for v in hbp) and any(
            not (math.isclose(h, r, rel_tol=1e-9, abs_tol=0.0) or (math.isnan(h) and math.isnan(r)))
            for h, r in zip(hbp, ref)):
        ax.plot(*with_walls(hbp), "--", color="tab:red", lw=1.2, label="regularised HBP, exact (bin means)")
    if semi:
        up = [(xi, s) for xi, s, r in zip(x, sim, rows) if r.get("side") == "upper"]
        lo = [(xi, s) for xi, s, r in zip(x, sim, rows) if r.get("side") == "lower"]
        ax.plot([p[0] for p in up], [p[1] for p in up], "o", ms=4, color="tab:blue",
                label="SPH, upper half (z >= z_c)")
        ax.plot([p[0] for p in lo], [p[1] for p in lo], "s", ms=4, color="tab:green",
                label="SPH, lower half (z < z_c)")
    else:
        ax.plot(x, sim, "o", ms=4, color="tab:blue", label="SPH (bin mean)")
    if geom == "channel":
        ax.set_xlabel("y / h  [-]  (y from the mid-plane, h the half-width)")
    elif geom == "pipe-semi":
        ax.set_xlabel("r / R  [-]  (negative: below the axis)")
    else:
        ax.set_xlabel("r / R  [-]")
    ax.set_ylabel("axial velocity u  [m/s]")
    if a.title:
        ax.set_title(a.title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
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
        sys.exit(f"plot_profile.py: {a.png}: cannot write: {e}")


if __name__ == "__main__":
    main()
