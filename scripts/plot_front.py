#!/usr/bin/python3
"""Surge front of dam-break runs against experiment.

Reads RUN/timeseries.csv (front_x_m) and RUN/run.json (the resolved scene: column width a from
blocks[0]) of each run folder, prints Z = x_front/a at T = t sqrt(2 g/a) = 0.5 ... 2.5 beside
Martin & Moyce (1952), Koshizuka & Oka (1996) and Ritter's inviscid bound Z = 1 + 2T, and plots
them to a PNG.

usage: plot_front.py RUN [RUN ...] --png FILE [--label TEXT ...]
"""
import argparse
import csv
import json
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "tests", "data")


def load_reference(name):
    rows = [l.split() for l in open(os.path.join(DATA, name)) if l.strip() and not l.startswith("#")]
    a = np.array([[float(v) for v in r[:2]] for r in rows])
    return a[:, 0], a[:, 1]


def load_run(run):
    cfg = json.load(open(os.path.join(run, "run.json")))["config"]
    block = cfg["blocks"][0]
    a = block["max"][0] - block["min"][0]
    x0 = block["min"][0]
    g = abs(cfg["gravity"]["g"][1])
    dx = cfg["discretisation"]["dx"]
    t, xf = [], []
    with open(os.path.join(run, "timeseries.csv")) as f:
        for row in csv.DictReader(f):
            t.append(float(row["time_s"]))
            xf.append(float(row["front_x_m"]))
    t, xf = np.array(t), np.array(xf)
    return {"T": t * math.sqrt(2 * g / a), "Z": (xf - x0) / a, "a": a, "dx": dx}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--png", required=True)
    ap.add_argument("--label", action="append")
    args = ap.parse_args()
    mm_T, mm_Z = load_reference("lethe_martin_moyce_n2eq2.txt")
    ko_T, ko_Z = load_reference("pysph_ko_data.txt")
    runs = [load_run(r) for r in args.runs]
    labels = args.label or [f"SPH, dx = a/{r['a'] / r['dx']:.0f}" for r in runs]

    print("Surge front Z = x/a against T = t sqrt(2g/a)  (bound: Martin & Moyce - 0.1 <= Z <= 1 + 2T)")
    head = f"{'T [-]':>6} " + " ".join(f"{l[-16:]:>16}" for l in labels)
    print(head + f" {'Martin&Moyce':>12} {'Koshizuka&Oka':>13} {'Ritter':>7}")
    ok = True
    for T in (0.5, 1.0, 1.5, 2.0, 2.5):
        zs = [float(np.interp(T, r["T"], r["Z"])) for r in runs]
        mm, ko = float(np.interp(T, mm_T, mm_Z)), float(np.interp(T, ko_T, ko_Z))
        ok &= all(mm - 0.1 <= z <= 1 + 2 * T for z in zs)
        print(f"{T:6.2f} " + " ".join(f"{z:16.3f}" for z in zs) + f" {mm:12.3f} {ko:13.3f} {1 + 2 * T:7.3f}")
    print("front within the experimental band and Ritter's bound:", "yes" if ok else "NO")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4.2), dpi=110)
    Tr = np.linspace(0, 3, 50)
    ax.plot(Tr, 1 + 2 * Tr, "k:", label="Ritter (inviscid), Z = 1 + 2T")
    ax.fill_between(mm_T, mm_Z - 0.1, 1 + 2 * mm_T, color="0.92", label="acceptance band")
    ax.plot(mm_T, mm_Z, "ko", ms=5, label="Martin & Moyce (1952)")
    ax.plot(ko_T, ko_Z, "ks", mfc="none", ms=5, label="Koshizuka & Oka (1996)")
    for r, l in zip(runs, labels):
        ax.plot(r["T"], r["Z"], "-", lw=1.6, label=l)
    ax.set_xlim(0, 3)
    ax.set_ylim(1, 5)
    ax.set_xlabel(r"$T = t\,\sqrt{2g/a}$  [-]")
    ax.set_ylabel(r"$Z = x_{front}/a$  [-]")
    ax.set_title("Dry-bed dam break: surge front")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    fig.savefig(args.png)
    print("plot:", args.png)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
