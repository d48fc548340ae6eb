"""Columns of a run's CSV and the statistics of a body's path over a time window, shared by the
migration scripts (migration_summary.py, results/migration_2d/d10_fixed/fix_table.py,
results/migration_2d/size_torque/size_trend.py) so that they all mean the same thing by an
equilibrium position, its scatter and its drift. Needs numpy."""
import csv

import numpy as np

T_SLACK = 1e-6   # a row written at t1 lands a rounding error past it; it is in the window


def columns(path, *keys):
    """The named columns of the CSV file at path, as float arrays, in the order given."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return [np.array([float(r[k]) for r in rows]) for k in keys]


def in_window(t, t0, t1):
    """Mask of the times t0 <= t <= t1."""
    return (t >= t0) & (t <= t1 + T_SLACK)


def window_stats(t, v, t0, t1):
    """(mean, std, drift per unit of t, count) of v over t0 <= t <= t1. The drift is the slope
    of a straight line fitted by least squares; it is nan below three points, and all three
    statistics are nan on an empty window."""
    m = in_window(t, t0, t1)
    n = int(np.count_nonzero(m))
    if n == 0:
        return float("nan"), float("nan"), float("nan"), 0
    drift = float(np.polyfit(t[m], v[m], 1)[0]) if n > 2 else float("nan")
    return float(np.mean(v[m])), float(np.std(v[m])), drift, n
