"""pair_compare.py: the table and figure of "d/D = 0.25, held flow rate, pair kernel correction"
(../README.md).

usage (from the repository root):
  /usr/bin/python3 bench/results/migration_2d/d10_pair/pair_compare.py [RUN]

Compares the release at r/R = -0.5 under the flow-rate drive with numerics.kernel_correction:
pair (RUN, default runs/mig_d10_pair/n050; its bodies.csv and drive.csv are thinned into this
folder as n050_bodies.csv and n050_drive.csv) against the same release with the default
(particle) correction (../d10_drive/n050_*.csv). Prints, per 2 s window, the mean drive force
over Poiseuille's 12 nu U / D^2 and the mean r/R of each, and writes pair_compare.png here.
Needs numpy and matplotlib (Debian's).
"""
import csv, os, sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

R, fP = 0.02, 12 * 5.75e-6 * 0.0503125 / 0.04**2
here = os.path.dirname(os.path.abspath(__file__))
run = sys.argv[1] if len(sys.argv) > 1 else "runs/mig_d10_pair/n050"


def thin(src, dst):
    """every row of src at a multiple of 0.1 s (and the header) into dst"""
    rows = list(csv.reader(open(src)))
    keep = [rows[0]] + [r for r in rows[1:] if abs(float(r[0]) * 10 - round(float(r[0]) * 10)) < 0.02]
    with open(dst, "w", newline="") as f:
        csv.writer(f).writerows(keep)


if os.path.isdir(run):
    thin(os.path.join(run, "bodies.csv"), os.path.join(here, "n050_bodies.csv"))
    thin(os.path.join(run, "drive.csv"), os.path.join(here, "n050_drive.csv"))


def series(folder):
    b = list(csv.DictReader(open(os.path.join(folder, "n050_bodies.csv"))))
    d = list(csv.DictReader(open(os.path.join(folder, "n050_drive.csv"))))
    tb = np.array([float(r["t_s"]) for r in b])
    rb = np.array([float(r["y_m"]) / R for r in b])
    td = np.array([float(r["t_s"]) for r in d])
    fd = np.array([float(r["body_force_x_m_s2"]) for r in d]) / fP
    return tb, rb, td, fd


runs = {"particle (default)": series(os.path.join(here, "..", "d10_drive")),
        "pair": series(here)}
end = min(v[0][-1] for v in runs.values())
print("| window s | force / Poiseuille, particle | pair | r/R, particle | pair |")
print("|---|---|---|---|---|")
for t0 in np.arange(0.0, np.floor(end / 2) * 2, 2.0):
    cells = []
    for k in ("f", "r"):
        for name, (tb, rb, td, fd) in runs.items():
            t, y = (td, fd) if k == "f" else (tb, rb)
            m = (t >= t0) & (t < t0 + 2)
            cells.append("%.3f" % y[m].mean())
    print("| %g-%g | %s |" % (t0, t0 + 2, " | ".join(cells)))

fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
for name, (tb, rb, td, fd) in runs.items():
    m = td <= end
    k = 10   # 1 s running mean of the force (rows every 0.1 s)
    ax[0].plot(td[m][k - 1:], np.convolve(fd[m], np.ones(k) / k, mode="valid"), label=name)
    ax[1].plot(tb[tb <= end], rb[tb <= end], label=name)
ax[0].set_ylabel("drive force / 12 nu U / D^2 (1 s mean)")
ax[1].set_ylabel("r/R")
ax[1].set_xlabel("t [s]")
ax[0].legend()
ax[0].set_title("d/D = 0.25, Re = 350 held, from r/R = -0.5: particle vs pair", fontsize=10)
fig.tight_layout()
fig.savefig(os.path.join(here, "pair_compare.png"), dpi=110)
print("wrote", os.path.join(here, "pair_compare.png"))
