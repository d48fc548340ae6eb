#!/usr/bin/env python3
"""Copy a finished (or stopped) body run into a results folder, small enough to commit.

usage (from the repository root):
  python3 bench/collect_run.py [--no-summary] DEST TAG=RUN [TAG=RUN ...]

For each TAG=RUN it writes, into DEST (created if missing):
  TAG_bodies.csv, TAG_drive.csv   RUN/bodies.csv and RUN/drive.csv thinned to the first row at
                                  or after every 0.1 s, plus the run's last row (a run without
                                  a flow-rate drive has no drive.csv, and gets none here);
  TAG.yaml                        RUN/scene.yaml, the scene the run was made from.
and copies RUN/../migration_summary.{txt,csv,png} when the sweep folder holding RUN has them
(bench/migration.sh writes them), unless --no-summary is given (for a folder that gathers runs
of several sweeps, whose summaries would overwrite each other). A file already in DEST is
replaced: DEST is a results folder that this script fills, not a place for anything else.
Needs only Python's standard library."""
import csv
import os
import shutil
import sys

STEP_S = 0.1


def thin_copy(src, dst, step=STEP_S):
    """Copy the CSV src to dst keeping the header, the first row at or after each multiple of
    step (column 0 is the time in s) and the last row."""
    with open(src) as f:
        rows = list(csv.reader(f))
    kept, next_t = [rows[0]], 0.0
    for r in rows[1:]:
        t = float(r[0])
        if t >= next_t - 1e-6:
            kept.append(r)
            next_t = round(t / step) * step + step
    if len(rows) > 1 and kept[-1] is not rows[-1]:
        kept.append(rows[-1])
    with open(dst, "w", newline="") as f:
        csv.writer(f, lineterminator="\n").writerows(kept)


def collect(dest, tag, run, summary=True):
    if not os.path.isfile(os.path.join(run, "bodies.csv")):
        sys.exit(f"collect_run: {run}/bodies.csv not found (is {run} a run folder with bodies?)")
    os.makedirs(dest, exist_ok=True)
    for part in ("bodies", "drive"):
        src = os.path.join(run, part + ".csv")
        if os.path.exists(src):
            thin_copy(src, os.path.join(dest, f"{tag}_{part}.csv"))
    scene = os.path.join(run, "scene.yaml")
    if os.path.exists(scene):
        shutil.copy(scene, os.path.join(dest, tag + ".yaml"))
    sweep = os.path.dirname(os.path.normpath(run))
    summaries = ("migration_summary.txt", "migration_summary.csv", "migration_summary.png")
    for name in summaries if summary else ():
        if os.path.exists(os.path.join(sweep, name)):
            shutil.copy(os.path.join(sweep, name), dest)
    print(f"collect_run: {run} -> {dest} as {tag}")


def main(argv):
    args = argv[1:]
    summary = not (args and args[0] == "--no-summary")
    if not summary:
        args = args[1:]
    if len(args) < 2 or any("=" not in a for a in args[1:]):
        sys.exit(__doc__)
    dest, pairs = args[0], args[1:]
    for a in pairs:
        tag, run = a.split("=", 1)
        if not tag or "/" in tag:
            sys.exit(f"collect_run: bad tag {tag!r} in {a!r} (a file-name prefix such as n025)")
        collect(dest, tag, run, summary)


if __name__ == "__main__":
    main(sys.argv)
