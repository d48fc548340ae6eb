#!/usr/bin/python3
"""Tables and plots from sluice_bench stage rows.

    bench/report.py CSV [CSV...] --out-dir DIR [--title T]

Writes DIR/table.md (one table per machine and scene), DIR/stages.png (stage times per
backend/precision, one panel per scene), DIR/roofline.png (one panel per machine/device) and,
when there are scenes named scaling_*, DIR/scaling.png (step throughput against n). Later rows
replace earlier ones with the same (machine, device, backend, precision, scene, n, stage).
"""
import argparse
import csv
import math
import os
import sys
import textwrap

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.lines import Line2D

HEADER = ("machine,device,backend,precision,scene,kernel,dim,n,neighbours,passes,stage,median_s,"
          "particle_steps_per_s,interactions_per_s,bytes_per_particle_step,gbytes_per_s,"
          "copy_gbytes_per_s,roofline_pct,flop_per_particle_step,gflop_per_s,peak_gflop_per_s,"
          "peak_pct").split(",")
KEY_FIELDS = ("machine", "device", "backend", "precision", "scene", "n", "stage")
KNOWN_STAGES = ("sort", "interaction", "integration", "search", "bodies")   # then any others, then step
TABLE_COLUMNS = (  # heading, field, scale
    ("ms", "median_s", 1e3),
    ("particle-steps/s", "particle_steps_per_s", 1.0),
    ("interactions/s", "interactions_per_s", 1.0),
    ("B/particle-step", "bytes_per_particle_step", 1.0),
    ("GB/s", "gbytes_per_s", 1.0),
    ("% of copy BW", "roofline_pct", 1.0),
    ("GFLOP/s", "gflop_per_s", 1.0),
    ("% of peak", "peak_pct", 1.0),
)
MARKERS = "osD^vPX*<>ph"
DEVICE_WIDTH = 32   # characters of a device name in plot labels


class ReportError(Exception):
    pass


# ---- reading ----

def num(row, field):
    """the field as a finite float, or None when it is empty or not a number"""
    try:
        x = float(row.get(field) or "")
    except ValueError:
        return None
    return x if math.isfinite(x) else None


def row_key(row):
    n = num(row, "n")
    return tuple(n if f == "n" and n is not None else row[f] for f in KEY_FIELDS)


def check_header(path, header):
    if header == HEADER:
        return
    missing = [f for f in HEADER if f not in header]
    extra = [f for f in header if f not in HEADER]
    detail = []
    if missing:
        detail.append("missing " + ", ".join(missing))
    if extra:
        detail.append("unexpected " + ", ".join(extra))
    if not detail:
        detail.append("columns in another order")
    raise ReportError(f"{path}: header differs from the sluice_bench schema ({'; '.join(detail)})\n"
                      f"  expected: {','.join(HEADER)}\n  found:    {','.join(header)}")


def read_csv(path):
    """the rows of one file as dicts; rows with the wrong number of fields are skipped"""
    if not os.path.isfile(path):
        raise ReportError(f"{path}: no such file")
    with open(path, newline="") as f:
        lines = csv.reader(f)
        header = next(lines, None)
        if header is None:
            raise ReportError(f"{path}: empty file (no header)")
        check_header(path, [h.strip() for h in header])
        rows = []
        for fields in lines:
            if not fields:
                continue
            if len(fields) != len(HEADER):
                print(f"report.py: {path}:{lines.line_num}: {len(fields)} fields, expected "
                      f"{len(HEADER)}; row skipped", file=sys.stderr)
                continue
            rows.append({h: v.strip() for h, v in zip(HEADER, fields)})
    return rows


def read_rows(paths):
    """all files' rows, the last one of each key kept"""
    latest = {}
    for path in paths:
        for row in read_csv(path):
            key = row_key(row)
            latest.pop(key, None)
            latest[key] = row
    return list(latest.values())


# ---- shared helpers ----

def stage_rank(stage):
    if stage in KNOWN_STAGES:
        return (0, KNOWN_STAGES.index(stage), "")
    if stage == "step":
        return (2, 0, "")
    return (1, 0, stage)


def ordered_stages(rows):
    return sorted({r["stage"] for r in rows}, key=stage_rank)


def n_value(row):
    n = num(row, "n")
    return n if n is not None else -1.0


def sig3(x):
    """x with 3 significant digits: 0.309, 18.4, 39.0, 1.05e8"""
    if x is None:
        return "–"
    if x == 0:
        return "0"
    x = float(f"{x:.2e}")
    e = math.floor(math.log10(abs(x)))
    if -3 <= e < 5:
        return f"{x:.{max(0, 2 - e)}f}"
    mantissa, exponent = f"{x:.2e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def short_device(device, width):
    return device if len(device) <= width else device[:width - 1] + "…"


def config_of(row, device_width=None):
    """what tells one benchmarked configuration from another, as short strings"""
    n = num(row, "n")
    device = row["device"] if device_width is None else short_device(row["device"], device_width)
    return {"machine": row["machine"], "device": device,
            "backend": row["backend"], "precision": row["precision"], "scene": row["scene"],
            "n": f"n={n:.0f}" if n is not None else "n=?"}


def labeller(rows, fields, always=()):
    """A function naming a row by `always` plus those of `fields` that differ between rows.
    Device names are shortened unless that makes two of them the same."""
    full = {r["device"] for r in rows}
    width = DEVICE_WIDTH if len({short_device(d, DEVICE_WIDTH) for d in full}) == len(full) else None
    configs = [config_of(r, width) for r in rows]
    varying = [f for f in fields if f in always or len({c[f] for c in configs}) > 1]
    return lambda row: " ".join(config_of(row, width)[f] for f in varying)


def group_by(rows, *fields):
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[f] for f in fields), []).append(r)
    return dict(sorted(groups.items()))


def largest_n_of_scaling_scenes(rows):
    """scaling_* scenes reduced to their largest n per configuration and stage (scaling.png has
    the rest); other scenes unchanged"""
    largest = {}
    for r in rows:
        if r["scene"].startswith("scaling_"):
            k = (r["machine"], r["device"], r["backend"], r["precision"], r["scene"], r["stage"])
            largest[k] = max(largest.get(k, -1.0), n_value(r))
    return [r for r in rows if not r["scene"].startswith("scaling_") or
            n_value(r) == largest[(r["machine"], r["device"], r["backend"], r["precision"],
                                   r["scene"], r["stage"])]]


def skip(path, why):
    """says why a figure is not written, and removes one left from an earlier report"""
    print(f"report.py: {why}, {os.path.basename(path)} not written", file=sys.stderr)
    if os.path.exists(path):
        os.remove(path)


def new_figure(title, nrows=1, ncols=1, size=(8.5, 5.0)):
    fig, axes = plt.subplots(nrows, ncols, figsize=size, squeeze=False, layout="constrained")
    if title:
        fig.suptitle(title)
    return fig, axes


def save(fig, path):
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(f"report.py: wrote {path}")


# ---- table.md ----

def md_cell(text):
    return str(text).replace("|", "\\|")


def table_lines(rows):
    heads = ["backend", "device", "precision", "n", "stage"] + [c[0] for c in TABLE_COLUMNS]
    lines = ["| " + " | ".join(heads) + " |", "|" + "---|" * len(heads)]
    order = sorted(rows, key=lambda r: (r["backend"], r["device"], r["precision"], n_value(r),
                                        stage_rank(r["stage"])))
    for r in order:
        n = num(r, "n")
        cells = [r["backend"], r["device"], r["precision"], f"{n:.0f}" if n is not None else "–",
                 r["stage"]]
        for _, field, scale in TABLE_COLUMNS:
            x = num(r, field)
            cells.append(sig3(None if x is None else x * scale))
        lines.append("| " + " | ".join(md_cell(c) for c in cells) + " |")
    return lines


def write_table(rows, path, title):
    out = [f"# {title}", ""] if title else []
    for (machine, scene), group in group_by(rows, "machine", "scene").items():
        out += [f"## {scene} on {machine or '(machine not given)'}", ""]
        out += table_lines(group) + [""]
    if not rows:
        out.append("No benchmark rows.")
    with open(path, "w") as f:
        f.write("\n".join(out).rstrip("\n") + "\n")
    print(f"report.py: wrote {path}")


# ---- stages.png ----

def stage_colours(rows):
    cmap = plt.get_cmap("tab10")
    return {s: cmap(i % 10) for i, s in enumerate(ordered_stages(rows))}


def plot_scene_stages(ax, scene, rows, colours):
    name = labeller(rows, ("backend", "precision", "machine", "device", "n"),
                    always=("backend", "precision"))
    configs = [name(r) for r in sorted(rows, key=lambda r: (r["machine"], r["device"],
                                                            r["backend"], r["precision"], n_value(r)))]
    configs = list(dict.fromkeys(configs))
    stages = [s for s in colours if any(r["stage"] == s for r in rows)]
    width = 0.8 / max(1, len(stages))
    for j, stage in enumerate(stages):
        xs, ys = [], []
        for r in rows:
            t = num(r, "median_s")
            if r["stage"] == stage and t is not None and t > 0:
                xs.append(configs.index(name(r)) + (j - (len(stages) - 1) / 2) * width)
                ys.append(1e3 * t)
        ax.bar(xs, ys, width, color=colours[stage], label=stage)
    ax.set_yscale("log")
    ax.set_xticks(range(len(configs)))
    ax.set_xticklabels(["\n".join(textwrap.wrap(c, 22)) for c in configs], fontsize=8)
    ax.set_ylabel("median time [ms]")
    ax.set_title(scene + (" (largest n)" if scene.startswith("scaling_") else ""))
    ax.grid(axis="y", which="both", alpha=0.3)
    ax.legend(title="stage", loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)


def config_count(rows):
    return len({(r["machine"], r["device"], r["backend"], r["precision"], n_value(r))
                for r in rows})


def write_stages(rows, path, title):
    rows = [r for r in largest_n_of_scaling_scenes(rows) if num(r, "median_s")]
    if not rows:
        return skip(path, "no stage times")
    scenes = group_by(rows, "scene")
    widest = max(config_count(g) for g in scenes.values())
    fig, axes = new_figure(title, len(scenes), 1, (max(7.0, 1.6 * widest + 3), 3.8 * len(scenes)))
    colours = stage_colours(rows)
    for ax, ((scene,), group) in zip(axes[:, 0], scenes.items()):
        plot_scene_stages(ax, scene, group, colours)
    save(fig, path)


# ---- roofline.png ----

def roofline_point(row):
    """(arithmetic intensity [flop/B], GFLOP/s), or None"""
    flop, byte, rate = (num(row, f) for f in ("flop_per_particle_step", "bytes_per_particle_step",
                                               "gflop_per_s"))
    if None in (flop, byte, rate) or min(flop, byte, rate) <= 0:
        return None
    return flop / byte, rate


def distinct_roofs(rows):
    """copy bandwidths [GB/s] and {precision: peak GFLOP/s} seen in the rows, 3 digits apart"""
    bandwidths = sorted({float(sig3(b)) for b in (num(r, "copy_gbytes_per_s") for r in rows)
                         if b and b > 0})
    peaks = {}
    for r in rows:
        p = num(r, "peak_gflop_per_s")
        if p and p > 0:
            peaks.setdefault(r["precision"], set()).add(float(sig3(p)))
    return bandwidths, peaks


def draw_roofs(ax, rows, x_lo, x_hi):
    bandwidths, peaks = distinct_roofs(rows)
    top = max([p for ps in peaks.values() for p in ps], default=None)
    xs = [x_lo * (x_hi / x_lo) ** (i / 100) for i in range(101)]
    for bw in bandwidths:
        ys = [bw * x if top is None else min(bw * x, top) for x in xs]
        ax.plot(xs, ys, color="black", lw=1.2, label=f"copy {sig3(bw)} GB/s")
    styles = iter(["--", ":", "-.", (0, (5, 1))] * 4)
    for precision, ps in sorted(peaks.items()):
        for p in sorted(ps):
            ax.plot([x_lo, x_hi], [p, p], color="dimgray", lw=1.2, ls=next(styles),
                    label=f"peak {precision} {sig3(p)} GFLOP/s")


def overlaps(a, b):
    return a[0] < b[1] and b[0] < a[1] and a[2] < b[3] and b[2] < a[3]


def label_points(ax, labels, marker_pt=5.0, line_pt=8.5):
    """The text of each label right of its marker, moved up or down a line at a time off other
    markers and labels. A label that repeats the text of one just above it is left out: the
    marker's shape says the same."""
    pt_per_px = 72.0 / ax.figure.dpi
    at = [tuple(pt_per_px * c for c in ax.transData.transform(xy)) for _, xy, _ in labels]
    boxes = [(x - marker_pt, x + marker_pt, y - marker_pt, y + marker_pt) for x, y in at]
    texts = []
    for (text, xy, colour), (x, y) in sorted(zip(labels, at), key=lambda l: -l[1][1]):
        width = 4.2 * len(text)
        box = lambda dy: (x + 7, x + 7 + width, y + dy - line_pt / 2, y + dy + line_pt / 2)
        near = (x - width, x + width, y - 3 * line_pt, y + 3 * line_pt)
        if any(t == text and overlaps(b, near) for t, b in texts):
            continue
        for dy in (k * line_pt for k in (0, -1, 1, -2, 2, -3, 3)):
            if not any(overlaps(box(dy), b) for b in boxes):
                break
        boxes.append(box(dy))
        texts.append((text, box(dy)))
        ax.annotate(text, xy, xytext=(7, dy), textcoords="offset points", fontsize=7,
                    color=colour, va="center")


def roofline_limits(points, rows):
    """axis limits that show every point, ridge and peak"""
    bandwidths, peaks = distinct_roofs(rows)
    tops = [p for ps in peaks.values() for p in ps]
    xs = [x for x, _ in points] + [p / bw for bw in bandwidths for p in tops]
    ys = [y for _, y in points]
    return min(xs) / 4, max(xs) * 4, min(ys) / 4, 2 * max(ys + tops)


def roofline_legend(ax, configs, colour, markers, stages):
    handles, _ = ax.get_legend_handles_labels()
    handles += [Line2D([], [], color=colour(c), marker="o", ls="none", label=c) for c in configs]
    handles += [Line2D([], [], color="gray", marker=markers[s], ls="none", label=s)
                for s in stages]
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7)


def plot_device_roofline(ax, machine, device, rows, markers):
    """the roofs and one marker per point; returns the point labels (text, (x, y), colour)"""
    points = [(r, roofline_point(r)) for r in rows if roofline_point(r)]
    name = labeller([r for r, _ in points], ("backend", "precision", "scene", "n"),
                    always=("backend", "precision"))
    configs = sorted({name(r) for r, _ in points})
    colour = lambda config: plt.get_cmap("tab10")(configs.index(config) % 10)
    x_lo, x_hi, y_lo, y_hi = roofline_limits([p for _, p in points], rows)
    draw_roofs(ax, rows, x_lo, x_hi)
    for r, (x, y) in points:
        ax.plot([x], [y], marker=markers[r["stage"]], color=colour(name(r)), ms=8, ls="none",
                mec="black", mew=0.5)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(x_lo, x_hi)
    ax.set_ylim(y_lo, y_hi)
    ax.set_xlabel("arithmetic intensity [flop/byte]")
    ax.set_ylabel("GFLOP/s")
    ax.set_title("\n".join(textwrap.wrap(f"{machine}: {device}", 60)), fontsize=9)
    ax.grid(which="both", alpha=0.3)
    stages = [s for s in markers if any(r["stage"] == s for r, _ in points)]
    roofline_legend(ax, configs, colour, markers, stages)
    return [(r["stage"], p, colour(name(r))) for r, p in points]


def write_roofline(rows, path, title):
    rows = largest_n_of_scaling_scenes(rows)
    devices = {k: g for k, g in group_by(rows, "machine", "device").items()
               if any(roofline_point(r) for r in g)}
    if not devices:
        return skip(path, "no rows with flop and byte counts")
    markers = {s: MARKERS[i % len(MARKERS)] for i, s in enumerate(ordered_stages(rows))}
    cols = min(2, len(devices))
    nrows = math.ceil(len(devices) / cols)
    fig, axes = new_figure(title, nrows, cols, (8.5 * cols, 5.0 * nrows))
    labels = [plot_device_roofline(ax, machine, device, group, markers)
              for ax, ((machine, device), group) in zip(axes.flat, devices.items())]
    for ax in list(axes.flat)[len(devices):]:
        ax.set_visible(False)
    fig.canvas.draw()   # final axes sizes, so that the labels can be spread in points
    for ax, ax_labels in zip(axes.flat, labels):
        label_points(ax, ax_labels)
    save(fig, path)


# ---- scaling.png ----

def write_scaling(rows, path, title):
    rows = [r for r in rows if r["scene"].startswith("scaling_") and r["stage"] == "step"
            and num(r, "n") and num(r, "particle_steps_per_s")]
    if not rows:
        return skip(path, "no step rows of scaling_* scenes")
    name = labeller(rows, ("scene", "backend", "precision", "machine", "device"),
                    always=("scene", "backend", "precision"))
    lines = {}
    for r in rows:
        lines.setdefault(name(r), []).append((num(r, "n"), num(r, "particle_steps_per_s")))
    fig, axes = new_figure(title)
    ax = axes[0, 0]
    for label, pts in sorted(lines.items()):
        pts.sort()
        ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=label)
    ax.set_xscale("log")
    rates = [num(r, "particle_steps_per_s") for r in rows]
    if max(rates) > 30 * min(rates):
        ax.set_yscale("log")
    else:
        ax.set_ylim(bottom=0)
    ax.set_xlabel("particles n")
    ax.set_ylabel("particle-steps/s (whole step)")
    ax.grid(which="both", alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), fontsize=8)
    save(fig, path)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("csv", nargs="+", help="sluice_bench stage CSV files")
    ap.add_argument("--out-dir", required=True, help="folder for table.md and the PNGs")
    ap.add_argument("--title", default="", help="title of the table and the figures")
    args = ap.parse_args(argv)
    try:
        rows = read_rows(args.csv)
    except ReportError as e:
        print(f"report.py: {e}", file=sys.stderr)
        return 2
    os.makedirs(args.out_dir, exist_ok=True)
    out = lambda name: os.path.join(args.out_dir, name)
    write_table(rows, out("table.md"), args.title)
    write_stages(rows, out("stages.png"), args.title)
    write_roofline(rows, out("roofline.png"), args.title)
    write_scaling(rows, out("scaling.png"), args.title)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
