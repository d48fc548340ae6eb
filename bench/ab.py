#!/usr/bin/env python3
"""Median stage times of two sluice_bench CSV files (base, new) and the speed-up base/new.
Reads the per-stage rows (column 'stage') or the older one-row-per-run layout (sort_s, ...)."""
import csv
import statistics
import sys

OLD_COLUMNS = {"sort": "sort_s", "interaction": "interaction_s", "integration": "integration_s",
               "step": "step_s"}


def stage_times(path):
    times = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            key = (row["scene"], row["backend"], row["precision"])
            if "stage" in row:
                times.setdefault(key + (row["stage"],), []).append(float(row["median_s"]))
            else:
                for stage, col in OLD_COLUMNS.items():
                    times.setdefault(key + (stage,), []).append(float(row[col]))
    return times


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: ab.py BASE.csv NEW.csv")
    base, new = stage_times(sys.argv[1]), stage_times(sys.argv[2])
    print(f"{'scene':24} {'backend':8} {'precision':9} {'stage':12} {'base ms':>9} {'new ms':>9} "
          f"{'base/new':>8}")
    for key in sorted(set(base) & set(new)):
        b, n = statistics.median(base[key]), statistics.median(new[key])
        print(f"{key[0]:24} {key[1]:8} {key[2]:9} {key[3]:12} {1e3 * b:9.3f} {1e3 * n:9.3f} "
              f"{b / n:8.3f}")


if __name__ == "__main__":
    main()
