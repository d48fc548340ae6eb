#!/usr/bin/python3
"""Conservation and drift of a sluice run, snapshot by snapshot: CSV, PNG and a summary row.

Usage: bench/drift.py RUN_DIR [--kind auto|hydrostatic|channel] [--csv FILE] [--png FILE]
                      [--summary FILE] [--name NAME]

Reads RUN_DIR/scene.yaml, RUN_DIR/overrides.txt, RUN_DIR/log.txt and every snap_*.h5 (in time
order), and writes one CSV row per snapshot (--csv), a figure of the drifts against time (--png)
and one row per run into a summary CSV shared by several runs (--summary; the row of the same
--name is replaced, the others are kept). The definitions of every column are in
bench/README.md, section "Long-run stability"; in short, with m = rho0 dp^dim the particle
mass (2D: per unit depth), M the fluid mass, rho0, c0, B = rho0 c0^2 / 7 of the scene:

  mass_nm         n_fluid m (constant by construction in this WCSPH)
  mass_in_domain  sum m over fluid particles inside the domain box
  mass_in_tank    sum m over fluid particles inside the tank (hydrostatic) or between the
                  channel walls (channel): a particle that leaks through a wall leaves it
  mass_rho        rho0 sum (m / rho) over fluid = rho0 x the fluid's SPH volume; its drift
                  is the drift of the mean density (compression of the fluid)
  px, py          sum m v over fluid
  ke              sum m |v|^2 / 2 over fluid
  pe              -sum m g . r over fluid (zero reference at y = 0)
  e_int           sum m e(rho) over fluid, the Tait internal (compression) energy
                  e(rho) = int_rho0^rho p(r)/r^2 dr = (B / rho0) ((s^6 - 1)/6 + 1/s - 1),
                  s = rho / rho0  (~ c0^2 (s - 1)^2 / 2 for small s - 1)
  e_int_wall      the same over the wall particles (DBC walls carry a continuity equation,
                  so they store compression energy; mDBC walls do not, theirs is extrapolated)
  e_total         ke + pe + e_int
"""
import argparse
import csv
import glob
import math
import os
import re
import sys

import h5py
import numpy as np
import yaml

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


# ---------------------------------------------------------------- scene ----------------------
def set_key(tree, dotted, value):
    keys = dotted.split(".")
    node = tree
    for k in keys[:-1]:
        node = node.setdefault(k, {})
    node[keys[-1]] = yaml.safe_load(value)


def load_scene(run):
    with open(os.path.join(run, "scene.yaml")) as f:
        sc = yaml.safe_load(f)
    ov = os.path.join(run, "overrides.txt")
    if os.path.exists(ov):
        for line in open(ov):
            line = line.strip()
            if line and "=" in line:
                k, v = line.split("=", 1)
                set_key(sc, k.strip(), v.strip())
    return sc


def run_log(run):
    """wall time, steps, particle-steps/s and status from log.txt"""
    info = {"wall_s": float("nan"), "steps_run": -1, "pps": float("nan"), "status": "unknown",
            "failure": ""}
    path = os.path.join(run, "log.txt")
    if not os.path.exists(path):
        return info
    text = open(path).read()
    m = re.search(r"summary: (\d+) steps to t = (\S+) s in ([0-9.]+) s wall, \d+ particles, "
                  r"(\S+) particle-steps/s", text)
    if m:
        info.update(steps_run=int(m.group(1)), wall_s=float(m.group(3)), pps=float(m.group(4)),
                    status="ok")
    m = re.search(r"health check failed at (.*)", text)
    if m:
        info["status"] = "health check failed"
        info["failure"] = m.group(1).strip()
    return info


def snapshots(run):
    snaps = []
    for s in glob.glob(os.path.join(run, "snap_*.h5")):
        with h5py.File(s, "r") as f:
            snaps.append((float(f.attrs["time"]), s))
    snaps.sort()
    return [s for _, s in snaps]


# ---------------------------------------------------------------- physics --------------------
def tait_energy(rho, rho0, B):
    """specific internal energy int_rho0^rho p/r^2 dr of p = B ((r/rho0)^7 - 1)"""
    s = rho / rho0
    x = s - 1.0
    # (s^6 - 1)/6 + 1/s - 1, written without cancellation: expand in x
    # (s^6-1)/6 = x + 5/2 x^2 + 10/3 x^3 + 5/2 x^4 + x^5 + x^6/6 ; 1/s - 1 = -x/(1+x)
    # sum = x^2/(1+x) + 5/2 x^2 + 10/3 x^3 + 5/2 x^4 + x^5 + x^6/6
    e = x * x / (1.0 + x) + 2.5 * x ** 2 + (10.0 / 3.0) * x ** 3 + 2.5 * x ** 4 + x ** 5 + x ** 6 / 6.0
    return B / rho0 * e


class Scene:
    def __init__(self, sc):
        self.dim = int(sc["dimensions"])
        self.rho0 = float(sc["fluid"]["density"])
        self.c0 = float(sc["fluid"]["sound_speed"])
        self.nu = float(sc["fluid"].get("viscosity", 1.0e-6))
        self.B = self.rho0 * self.c0 ** 2 / 7.0
        num = sc["numerics"]
        self.dp = float(num["dp"])
        self.h = float(num.get("h_over_dp", 1.3)) * self.dp
        self.walls = num.get("walls", "dbc")
        self.visc = num.get("viscosity", "artificial")
        self.m = self.rho0 * self.dp ** self.dim
        forces = sc.get("forces") or {}
        self.g = np.array(forces.get("gravity", [0.0] * self.dim), float)
        self.f = np.array(forces.get("body_force", [0.0] * self.dim), float)
        self.dmin = np.array(sc["domain"]["min"], float)
        self.dmax = np.array(sc["domain"]["max"], float)
        self.pieces = sc["geometry"]
        self.box = next((p["box"] for p in self.pieces if "box" in p), None)
        self.block = next((p["fluid_block"] for p in self.pieces if "fluid_block" in p), None)
        self.channel = next((p["channel"] for p in self.pieces if "channel" in p), None)


def load(path, dim):
    with h5py.File(path, "r") as f:
        d = {k: f[k][...].astype(float) for k in ("x", "y", "vx", "vy", "rho", "p")}
        if dim == 3:
            d["z"] = f["z"][...].astype(float)
            d["vz"] = f["vz"][...].astype(float)
        d["kind"] = f["kind"][...]
        d["time"] = float(f.attrs["time"])
        d["step"] = int(f.attrs["step"])
    return d


def common(d, S):
    """the columns every run gets"""
    fl = d["kind"] == 0
    wl = ~fl
    m = S.m
    pos = [d["x"], d["y"]] + ([d["z"]] if S.dim == 3 else [])
    vel = [d["vx"], d["vy"]] + ([d["vz"]] if S.dim == 3 else [])
    inside = np.ones(fl.sum(), bool)
    for a in range(S.dim):
        inside &= (pos[a][fl] >= S.dmin[a]) & (pos[a][fl] <= S.dmax[a])
    rho = d["rho"][fl]
    v2 = sum(v[fl] ** 2 for v in vel)
    r = {
        "time": d["time"], "step": d["step"], "n_fluid": int(fl.sum()),
        "mass_nm": fl.sum() * m,
        "mass_in_domain": inside.sum() * m,
        "mass_rho": S.rho0 * np.sum(m / rho),
        "px": m * vel[0][fl].sum(), "py": m * vel[1][fl].sum(),
        "ke": 0.5 * m * v2.sum(),
        "pe": -m * sum(S.g[a] * pos[a][fl].sum() for a in range(S.dim)),
        "e_int": m * tait_energy(rho, S.rho0, S.B).sum(),
        "e_int_wall": m * tait_energy(d["rho"][wl], S.rho0, S.B).sum(),
        "rho_dev_mean": np.mean(np.abs(rho / S.rho0 - 1.0)),
        "rho_dev_max": np.max(np.abs(rho / S.rho0 - 1.0)),
        "rho_mean_rel": np.mean(rho) / S.rho0 - 1.0,
        "max_v": math.sqrt(v2.max()), "rms_v": math.sqrt(v2.mean()),
    }
    if S.dim == 3:
        r["pz"] = m * vel[2][fl].sum()
    r["e_total"] = r["ke"] + r["pe"] + r["e_int"]
    return r


def hydrostatic(d, S, H, g):
    """validation.md section 5 measures (definitions of tools/hydrostatic_error.py and
    tests/test_validation.c: H from the fluid's mass, mid band 0.2 < x < 0.8 of the tank)"""
    fl = d["kind"] == 0
    x, y, p = d["x"][fl], d["y"][fl], d["p"][fl]
    dp = S.dp
    x0, x1 = S.box["min"][0], S.box["max"][0]
    y0 = S.box["min"][1]
    Lx = x1 - x0
    pe = S.rho0 * g * (H - (y - y0))
    r = {}
    r["mass_in_tank"] = np.sum((x >= x0) & (x <= x1) & (y >= y0)) * S.m
    # density against the Tait density of the depth below the fluid's-mass surface
    rho_h = S.rho0 * (1.0 + S.rho0 * g * (H - (y - y0)) / S.B) ** (1.0 / 7.0)
    r["rho_hs_dev_mean"] = np.mean(np.abs(d["rho"][fl] / rho_h - 1.0))
    r["rho_hs_dev_max"] = np.max(np.abs(d["rho"][fl] / rho_h - 1.0))
    r["p_L2_rel"] = math.sqrt(np.sum((p - pe) ** 2) / np.sum(pe ** 2))
    r["p_Linf_rel"] = np.max(np.abs(p - pe)) / (S.rho0 * g * H)
    # free surface: in each dp-wide column the highest fluid particle, + dp/2 (the lattice puts
    # the top row dp/2 below the block's top); the mean over the columns
    col = np.floor((x - x0) / dp).astype(int)
    ncol = int(round(Lx / dp))
    top = np.full(ncol, np.nan)
    for c in range(ncol):
        sel = col == c
        if sel.any():
            top[c] = y[sel].max()
    r["H_surf"] = np.nanmean(top) + 0.5 * dp - y0
    r["H_surf_min"] = np.nanmin(top) + 0.5 * dp - y0
    r["H_surf_max"] = np.nanmax(top) + 0.5 * dp - y0
    r["H_vol"] = np.sum(S.m / d["rho"][fl]) / Lx          # 2D: m / rho is an area
    # pressure against the measured surface (the column shortens by ~ g H / (2 c0^2) H)
    pe_s = S.rho0 * g * (r["H_surf"] - (y - y0))
    r["p_L2_rel_surf"] = math.sqrt(np.sum((p - pe_s) ** 2) / np.sum(pe_s ** 2))
    mid = (x > x0 + 0.2 * Lx) & (x < x0 + 0.8 * Lx)
    low = mid & (y < y0 + dp)
    r["gap_dp"] = (np.mean(y[low] - y0) - 0.5 * dp) / dp if low.any() else np.nan
    r["p_bottom_row_rel"] = (np.mean(p[low]) / (S.rho0 * g * (H - 0.5 * dp)) - 1.0
                             if low.any() else np.nan)
    fit = mid & (y < y0 + H - 2.0 * 2.0 * S.h)
    if fit.sum() > 2:
        r["dpdy_rel"] = -np.polyfit(y[fit], p[fit], 1)[0] / (S.rho0 * g)
    else:
        r["dpdy_rel"] = np.nan
    wl = d["kind"] != 0
    xw, yw, pw = d["x"][wl], d["y"][wl], d["p"][wl]
    bed = (xw > x0 + 0.2 * Lx) & (xw < x0 + 0.8 * Lx) & (yw < y0) & (yw > y0 - dp)
    r["p_wall_row_rel"] = (np.mean(pw[bed]) / (S.rho0 * g * (H + 0.5 * dp)) - 1.0
                           if bed.any() else np.nan)
    return r


def channel(d, S):
    fl = d["kind"] == 0
    y, vx, rho = d["y"][fl], d["vx"][fl], d["rho"][fl]
    ylo, yhi = float(S.channel["y_min"]), float(S.channel["y_max"])
    Lx = S.dmax[0] - S.dmin[0]
    W = yhi - ylo
    mu = S.nu * S.rho0
    r = {}
    r["mass_in_tank"] = np.sum((y >= ylo) & (y <= yhi)) * S.m
    r["Q"] = np.sum(S.m / rho * vx) / Lx                      # flow rate per unit depth
    r["Q_m"] = np.sum(S.m * vx) / (S.rho0 * Lx)             # from the momentum
    r["u_max"] = vx.max()
    r["power_in"] = S.m * (S.f[0] * d["vx"][fl].sum() + S.f[1] * d["vy"][fl].sum()
                           + (S.f[2] * d["vz"][fl].sum() if S.dim == 3 else 0.0))
    # viscous dissipation of the row-averaged profile: mu Lx int (du/dy)^2 dy over the
    # piecewise-linear profile through the wall (u = 0 at the wall surface: the mDBC interface,
    # the first wall layer for DBC) and the bin means of dp-wide rows
    nb = int(round(W / S.dp))
    b = np.clip(np.floor((y - ylo) / S.dp).astype(int), 0, nb - 1)
    cnt = np.bincount(b, minlength=nb)
    ub = np.bincount(b, weights=vx, minlength=nb) / np.maximum(cnt, 1)
    yb = np.bincount(b, weights=y, minlength=nb) / np.maximum(cnt, 1)
    ok = cnt > 0
    off = 0.0 if S.walls == "mdbc" else 0.5 * S.dp
    yy = np.concatenate([[ylo - off], yb[ok], [yhi + off]])
    uu = np.concatenate([[0.0], ub[ok], [0.0]])
    r["dissipation"] = mu * Lx * np.sum(np.diff(uu) ** 2 / np.diff(yy))
    return r


# ---------------------------------------------------------------- run ------------------------
def analyse(run, kind):
    sc = load_scene(run)
    S = Scene(sc)
    if kind == "auto":
        kind = "channel" if S.channel is not None else ("hydrostatic" if S.box is not None
                                                       and np.any(S.g) else "generic")
    files = snapshots(run)
    if not files:
        raise SystemExit(f"{run}: no snap_*.h5 files")
    rows = []
    d0 = load(files[0], S.dim)
    nf0 = int((d0["kind"] == 0).sum())
    ref = {"kind": kind}
    if kind == "hydrostatic":
        g = float(np.linalg.norm(S.g))
        Lx = S.box["max"][0] - S.box["min"][0]
        if S.dim != 2:
            raise SystemExit("hydrostatic analysis: 2D tanks only")
        H = nf0 * S.dp ** 2 / Lx                      # the depth from the fluid's mass
        ref.update(g=g, H=H, M=nf0 * S.m, U=math.sqrt(g * H), E=nf0 * S.m * g * H,
                   tscale=math.sqrt(g / H))
    elif kind == "channel":
        W = float(S.channel["y_max"]) - float(S.channel["y_min"])
        Lx = S.dmax[0] - S.dmin[0]
        G = S.rho0 * S.f[0]
        mu = S.nu * S.rho0
        hw = W / 2.0
        umax = G * hw ** 2 / (2.0 * mu)
        Qref = 4.0 / 3.0 * umax * hw
        ref.update(W=W, G=G, mu=mu, u_max=umax, Q=Qref, M=nf0 * S.m, U=Qref / W,
                   KE=S.rho0 * Lx * umax ** 2 / 2.0 * hw * 16.0 / 15.0,
                   P=G * Qref * Lx, E=S.rho0 * Lx * umax ** 2 / 2.0 * hw * 16.0 / 15.0,
                   tscale=S.nu * math.pi ** 2 / W ** 2)
    else:
        ref.update(M=nf0 * S.m, U=1.0, E=1.0, tscale=1.0)
    for fpath in files:
        d = d0 if fpath == files[0] else load(fpath, S.dim)
        r = common(d, S)
        r["snapshot"] = os.path.basename(fpath)
        if kind == "hydrostatic":
            r.update(hydrostatic(d, S, ref["H"], ref["g"]))
        elif kind == "channel":
            r.update(channel(d, S))
        rows.append(r)
    # derived, normalised columns
    first = rows[0]
    work = diss = 0.0
    for i, r in enumerate(rows):
        r["t_nondim"] = r["time"] * ref["tscale"]
        r["mass_nm_rel"] = r["mass_nm"] / first["mass_nm"] - 1.0
        r["mass_in_domain_rel"] = r["mass_in_domain"] / first["mass_in_domain"] - 1.0
        r["mass_rho_rel"] = r["mass_rho"] / first["mass_rho"] - 1.0
        if "mass_in_tank" in r:
            r["mass_in_tank_rel"] = r["mass_in_tank"] / first["mass_in_tank"] - 1.0
        r["px_n"] = r["px"] / (ref["M"] * ref["U"])
        r["py_n"] = r["py"] / (ref["M"] * ref["U"])
        r["ke_n"] = r["ke"] / ref["E"]
        r["e_int_n"] = r["e_int"] / ref["E"]
        r["dE_n"] = (r["e_total"] - first["e_total"]) / ref["E"]
        if kind == "hydrostatic":
            r["max_v_n"] = r["max_v"] / ref["U"]
            r["rms_v_n"] = r["rms_v"] / ref["U"]
            r["H_surf_drift_dp"] = (r["H_surf"] - first["H_surf"]) / S.dp
            r["dE_wall_n"] = (r["e_total"] + r["e_int_wall"] - first["e_total"]
                              - first["e_int_wall"]) / ref["E"]
        if kind == "channel":
            r["Q_rel"] = r["Q"] / ref["Q"]
            r["ke_ss"] = r["ke"] / ref["KE"]
            r["power_in_n"] = r["power_in"] / ref["P"]
            r["dissipation_n"] = r["dissipation"] / ref["P"]
            if i > 0:
                p = rows[i - 1]
                work += 0.5 * (p["power_in"] + r["power_in"]) * (r["time"] - p["time"])
                diss += 0.5 * (p["dissipation"] + r["dissipation"]) * (r["time"] - p["time"])
            r["work_in"] = work
            r["dissipated"] = diss
            stored = r["ke"] + r["e_int"] - first["ke"] - first["e_int"]
            r["dE_n"] = stored / ref["E"]
            # energy balance: work in = stored + dissipated (trapezoid rule in time between
            # snapshots, dissipation of the row-averaged profile)
            r["balance_residual_rel"] = (work - stored - diss) / work if work > 0 else 0.0
    return kind, S, ref, rows


def last_half(rows, key):
    """(end - value at half time), linear-fit change over the second half"""
    t = np.array([r["time"] for r in rows])
    v = np.array([r[key] for r in rows])
    sel = t >= 0.5 * t[-1]
    if sel.sum() < 3:
        return float("nan"), float("nan")
    k = np.polyfit(t[sel], v[sel], 1)[0]
    return v[-1] - v[sel][0], k * (t[sel][-1] - t[sel][0])


def summary(name, run, kind, S, ref, rows, info):
    first, last = rows[0], rows[-1]
    early = rows[1] if len(rows) > 1 else rows[0]
    s = {"run": name, "kind": kind, "walls": S.walls, "n": len(load(snapshots(run)[0], S.dim)["kind"]),
         "n_fluid": first["n_fluid"], "status": info["status"], "failure": info["failure"],
         "steps": last["step"], "t_end_s": last["time"], "t_end_nondim": last["t_nondim"],
         "wall_s": info["wall_s"], "particle_steps_per_s": info["pps"], "snapshots": len(rows)}

    def mx(key):
        return max(abs(r[key]) for r in rows)
    s["mass_nm_rel_end"] = last["mass_nm_rel"]
    s["mass_in_domain_rel_end"] = last["mass_in_domain_rel"]
    s["mass_in_tank_rel_end"] = last.get("mass_in_tank_rel", float("nan"))
    s["mass_rho_rel_end"] = last["mass_rho_rel"]
    s["mass_rho_rel_maxabs"] = mx("mass_rho_rel")
    s["mass_rho_rel_lasthalf"] = last_half(rows, "mass_rho_rel")[0]
    s["px_n_maxabs"] = mx("px_n")
    s["py_n_maxabs"] = mx("py_n")
    s["px_n_end"] = last["px_n"]
    s["py_n_end"] = last["py_n"]
    s["dE_n_end"] = last["dE_n"]
    s["dE_n_lasthalf"], s["dE_n_lasthalf_fit"] = last_half(rows, "dE_n")
    s["ke_n_max"] = mx("ke_n")
    s["ke_n_end"] = last["ke_n"]
    s["rho_dev_mean_t0"] = first["rho_dev_mean"]
    s["rho_dev_mean_end"] = last["rho_dev_mean"]
    s["rho_dev_max_t0"] = first["rho_dev_max"]
    s["rho_dev_max_end"] = last["rho_dev_max"]
    s["rho_dev_max_max"] = mx("rho_dev_max")
    s["rho_mean_rel_lasthalf"] = last_half(rows, "rho_mean_rel")[0]
    if kind == "hydrostatic":
        s["dE_wall_n_end"] = last["dE_wall_n"]
        for k in ("rho_hs_dev_mean", "rho_hs_dev_max", "p_L2_rel", "p_Linf_rel", "p_L2_rel_surf", "max_v_n", "rms_v_n", "gap_dp",
                  "p_wall_row_rel", "p_bottom_row_rel", "dpdy_rel"):
            s[k + "_t0"] = first[k]
            s[k + "_first"] = early[k]
            s[k + "_end"] = last[k]
        s["p_L2_rel_lasthalf"] = last_half(rows, "p_L2_rel")[0]
        s["max_v_n_max"] = mx("max_v_n")
        s["max_v_n_lasthalf_mean"] = float(np.mean([r["max_v_n"] for r in rows
                                                    if r["time"] >= 0.5 * last["time"]]))
        s["H_surf_t0"] = first["H_surf"]
        s["H_surf_end"] = last["H_surf"]
        s["H_surf_drift_dp_end"] = last["H_surf_drift_dp"]
        s["H_surf_drift_dp_lasthalf"] = last_half(rows, "H_surf_drift_dp")[0]
        s["H_vol_end"] = last["H_vol"]
    if kind == "channel":
        t = np.array([r["time"] for r in rows])
        ke = np.array([r["ke"] for r in rows])
        within = np.where(np.abs(ke / ke[-1] - 1.0) > 0.01)[0]
        s["t_ke_within_1pct_s"] = t[within[-1] + 1] if len(within) and within[-1] + 1 < len(t) else t[0]
        s["Q_rel_end"] = last["Q_rel"]
        dq, dqf = last_half(rows, "Q_rel")
        s["Q_rel_lasthalf"] = dq
        s["Q_rel_lasthalf_fit"] = dqf
        sel = t >= 0.5 * t[-1]
        q = np.array([r["Q_rel"] for r in rows])[sel]
        s["Q_rel_lasthalf_range"] = q.max() - q.min()
        s["ke_ss_end"] = last["ke_ss"]
        s["ke_ss_lasthalf"] = last_half(rows, "ke_ss")[0]
        s["dissipation_over_power_lasthalf"] = float(np.mean(
            [r["dissipation"] / r["power_in"] for r, ss in zip(rows, sel) if ss]))
        s["power_in_n_end"] = last["power_in_n"]
        s["balance_residual_rel_end"] = last["balance_residual_rel"]
        s["u_max_rel_end"] = last["u_max"] / ref["u_max"]
    return s


def write_csv(path, rows):
    keys = []
    for r in rows:
        for k in r:
            if k not in keys:
                keys.append(k)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys, restval="")
        w.writeheader()
        for r in rows:
            w.writerow({k: (("%.9g" % v) if isinstance(v, float) else v) for k, v in r.items()})


def merge_summary(path, s):
    rows = []
    if os.path.exists(path):
        with open(path, newline="") as f:
            rows = [r for r in csv.DictReader(f) if r.get("run") != s["run"]]
    rows.append(s)
    order = ["longrun_hydrostatic_dbc", "longrun_hydrostatic_mdbc", "longrun_channel_newtonian"]
    def key(r):
        base = r["run"].replace("_f64", "").replace("_nodelta", "")
        return ("_nodelta" in r["run"], "_f64" in r["run"],
                order.index(base) if base in order else 9, r["run"])
    rows.sort(key=key)
    write_csv(path, rows)


def plot(path, name, kind, S, ref, rows, info):
    t = np.array([r["time"] for r in rows])

    def col(k):
        return np.array([r.get(k, np.nan) for r in rows], float)
    fig, ax = plt.subplots(2, 4, figsize=(17, 7.5))
    ax = ax.ravel()
    status = info["status"] + (f" ({info['failure'][:60]})" if info["failure"] else "")
    fig.suptitle(f"{name}: {rows[-1]['step']} steps to t = {t[-1]:.3g} s, {S.walls.upper()} walls, "
                 f"wall {info['wall_s']:.0f} s, {status}", fontsize=11)
    a = ax[0]
    a.plot(t, col("mass_in_domain_rel"), label="fluid mass in domain / M0 - 1")
    a.plot(t, col("mass_in_tank_rel"), "--", label="fluid mass in tank/channel / M0 - 1")
    a.plot(t, col("mass_rho_rel"), label="rho0 sum(m/rho) / t0 - 1")
    a.set_title("mass")
    a.legend(fontsize=7)
    a = ax[1]
    a.plot(t, col("px_n"), label="Px / (M U)")
    a.plot(t, col("py_n"), label="Py / (M U)")
    a.set_title("momentum (U = %s)" % ("sqrt(gH)" if kind == "hydrostatic" else "Q_ref / W"))
    a.legend(fontsize=7)
    a = ax[2]
    if kind == "hydrostatic":
        a.plot(t, col("dE_n"), label="(E - E0) / (M g H), fluid")
        a.plot(t, col("dE_wall_n"), ":", label="same + wall internal energy")
        a.set_title("total energy drift (KE + PE + internal)")
    else:
        a.plot(t, col("work_in") / ref["E"], label="body-force work W")
        a.plot(t, col("dissipated") / ref["E"], "--", label="viscous dissipation (binned profile)")
        a.plot(t, col("dE_n"), label="stored: KE + E_int - t0")
        a.set_ylabel("/ KE_ref")
        a.set_yscale("log")
        b = a.twinx()
        b.plot(t, col("balance_residual_rel"), "k:", label="(W - stored - dissipated) / W")
        b.legend(fontsize=7, loc="lower right")
        a.set_title("cumulative energy balance")
    a.legend(fontsize=7)
    a = ax[3]
    if kind == "hydrostatic":
        a.semilogy(t[1:], col("ke_n")[1:], label="KE / (M g H)")
        a.set_title("kinetic energy")
    else:
        a.plot(t, col("ke_ss"), label="KE / KE_ref (Poiseuille)")
        a.plot(t, col("Q_rel"), "--", label="Q / Q_ref")
        a.set_ylim(0, 1.2)
        a.set_title("approach to steady state")
    a.legend(fontsize=7)
    a = ax[4]
    a.semilogy(t, col("rho_dev_mean"), label="mean |rho/rho0 - 1|")
    a.semilogy(t, col("rho_dev_max"), label="max |rho/rho0 - 1|")
    if kind == "hydrostatic":
        a.semilogy(t[1:], col("rho_hs_dev_mean")[1:], "--", label="mean |rho/rho_Tait(depth) - 1|")
        a.semilogy(t[1:], col("rho_hs_dev_max")[1:], "--", label="max |rho/rho_Tait(depth) - 1|")
    a.set_title("density field (fluid)")
    a.legend(fontsize=7)
    a = ax[5]
    if kind == "hydrostatic":
        a.plot(t, col("p_L2_rel"), label="p L2_rel vs rho0 g (H - y)")
        a.plot(t, col("p_Linf_rel"), label="p L_inf / (rho0 g H)")
        a.plot(t, col("p_L2_rel_surf"), ":", label="p L2_rel vs measured surface")
        a.plot(t, col("p_wall_row_rel"), "--", label="bed wall row p / (rho0 g (H+dp/2)) - 1")
        a.set_title("pressure error")
    else:
        a.plot(t, col("power_in_n"), label="body-force power / P_ref")
        a.plot(t, col("dissipation_n"), "--", label="viscous dissipation / P_ref")
        a.set_ylim(0, 1.3)
        a.set_title("energy balance (P_ref = G Q_ref L)")
    a.legend(fontsize=7)
    a = ax[6]
    if kind == "hydrostatic":
        a.semilogy(t[1:], col("max_v_n")[1:], label="max|u| / sqrt(gH)")
        a.semilogy(t[1:], col("rms_v_n")[1:], label="rms|u| / sqrt(gH)")
        a.axhline(1e-3, color="k", lw=0.5, ls=":")
        a.set_title("spurious velocity")
    else:
        late = t >= 0.5 * t[-1]
        for k, lab in (("Q_rel", "Q"), ("ke_ss", "KE"), ("px_n", "Px")):
            v = col(k)
            a.semilogy(t[1:], np.abs(v[1:] / v[late].mean() - 1.0) + 1e-12,
                       label=f"|{lab} / mean of last half - 1|")
        a.set_ylim(1e-7, 2)
        a.set_title("approach to steady state (log)")
    a.legend(fontsize=7)
    a = ax[7]
    if kind == "hydrostatic":
        a.plot(t, col("H_surf_drift_dp"), label="free surface H - H(0) [dp]")
        a.plot(t, col("gap_dp"), label="bed gap (lowest row - dp/2) [dp]")
        a.plot(t, (col("H_vol") - col("H_vol")[0]) / S.dp, ":", label="volume depth drift [dp]")
        a.set_title("free surface and wall gap")
    else:
        a.plot(t, col("rho_mean_rel"), label="mean rho/rho0 - 1")
        a.plot(t, col("py_n"), label="Py / (M U)")
        a.set_title("density and transverse momentum")
    a.legend(fontsize=7)
    for a in ax:
        a.set_xlabel("t [s]")
        a.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run")
    ap.add_argument("--kind", default="auto", choices=["auto", "hydrostatic", "channel", "generic"])
    ap.add_argument("--csv")
    ap.add_argument("--png")
    ap.add_argument("--summary")
    ap.add_argument("--name", help="run name in the summary (default: the folder's name)")
    a = ap.parse_args()
    name = a.name or os.path.basename(os.path.normpath(a.run))
    kind, S, ref, rows = analyse(a.run, a.kind)
    info = run_log(a.run)
    write_csv(a.csv or os.path.join(a.run, "drift.csv"), rows)
    if a.png != "":
        plot(a.png or os.path.join(a.run, "drift.png"), name, kind, S, ref, rows, info)
    s = summary(name, a.run, kind, S, ref, rows, info)
    if a.summary:
        merge_summary(a.summary, s)
    for k, v in s.items():
        print(f"{k} = {v}")


if __name__ == "__main__":
    sys.exit(main())
