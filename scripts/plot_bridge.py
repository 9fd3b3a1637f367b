#!/usr/bin/env python3
"""Plots of a bridge_scour run folder (docs/bridge.md): scour profiles at the reporting times,
the maximum-scour history against the paper's values, the time-averaged bed shear stress, the
deck force history, a velocity/pressure picture near the deck for each reporting time
(the paper's figures 13-19) and the deck probes' pressure along the underside and front face.

usage: plot_bridge.py RUN_DIR
"""
import csv
import glob
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PAPER = {1.8: 0.9, 5.0: 3.0, 10.0: 3.8, 15.0: 3.8, 20.0: 3.9}  # max scour [cm], hb = 0.5 m


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    head, body = rows[0], rows[1:]
    data = np.array([[float(v) if v not in ("", "nan") else np.nan for v in r] for r in body])
    return head, data.reshape(len(body), len(head))


def deck_box(cfg):
    b = cfg["bridge"]
    return b["deck_length"], b["opening_height"], b["deck_thickness"]


def draw_deck(ax, cfg):
    L, hb, t = deck_box(cfg)
    ax.add_patch(plt.Rectangle((0, hb), L, t, color="0.3", zorder=5))


def main(run):
    summary = json.load(open(os.path.join(run, "summary.json")))
    cfg = json.load(open(os.path.join(run, "run.json")))["config"]
    L, hb, t_deck = deck_box(cfg)
    dpi = 90

    # Scour profiles at the reporting times.
    head, d = read_csv(os.path.join(run, "profiles.csv"))
    fig, ax = plt.subplots(figsize=(8, 3.2))
    colour = {}
    for k in range(1, len(head)):  # the beds at each time, then (dashed) their 1 s means
        t = re.search(r"t([0-9.]+)s", head[k]).group(1)
        mean = head[k].startswith("y_bed_mean_")
        c = colour.setdefault(t, f"C{len(colour) % 10}")
        ax.plot(d[:, 0], 100 * d[:, k], "--" if mean else "-", color=c, lw=0.8 if mean else 1.2,
                label=f"mean over the 1 s to {t} s" if mean else f"t = {t} s")
    ax.axvspan(0, L, color="0.85", zorder=0, label="deck")
    ax.set_xlim(-L, 2 * L)
    ax.set_xlabel("x [m] (0: deck upstream edge)")
    ax.set_ylabel("bed surface y_bed [cm]")
    ax.set_title(f"Bed profiles, hb = {hb} m, dx = {summary['dx_m']} m")
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "scour_profiles.png"), dpi=dpi)
    plt.close(fig)

    # Maximum scour history with the paper's values.
    head, h = read_csv(os.path.join(run, "scour_history.csv"))
    col = {n: i for i, n in enumerate(head)}
    fig, ax = plt.subplots(figsize=(6, 3.2))
    if "max_scour_under_deck_m" in col:
        ax.plot(h[:, 0], 100 * h[:, col["max_scour_under_deck_m"]],
                label="libsph, under the deck (x = 0 ... L)")
        ax.plot(h[:, 0], 100 * h[:, col["max_scour_m"]], color="0.6", lw=0.7,
                label="libsph, window (x = -L ... 2L)")
    else:
        ax.plot(h[:, 0], 100 * h[:, col["max_scour_m"]], label="libsph")
    ax.plot(list(PAPER), list(PAPER.values()), "ks", label="paper (fig. 18)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("max scour depth y_s [cm]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "scour_history.png"), dpi=dpi)
    plt.close(fig)

    # Deck force.
    fig, ax = plt.subplots(figsize=(6, 3.2))
    ax.plot(h[:, 0], h[:, col["deck_drag_N_per_m"]] / 1e3, label="drag (x)")
    ax.plot(h[:, 0], h[:, col["deck_lift_N_per_m"]] / 1e3, label="lift (y)")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("force on the deck [kN/m]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "deck_force.png"), dpi=dpi)
    plt.close(fig)

    # Time-averaged bed shear stress.
    head, s = read_csv(os.path.join(run, "bed_shear.csv"))
    fig, ax = plt.subplots(figsize=(8, 3.2))
    for k in range(1, len(head)):
        t = re.search(r"t([0-9.]+)s", head[k]).group(1)
        ax.plot(s[:, 0], s[:, k], label=f"mean up to t = {t} s")
    ax.axvspan(0, L, color="0.85", zorder=0)
    ax.set_xlim(-L, 2 * L)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("bed shear stress [Pa]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "bed_shear.png"), dpi=dpi)
    plt.close(fig)

    # Velocity and pressure near the deck (figures 13-17).
    for path in sorted(glob.glob(os.path.join(run, "deck_field_t*.csv"))):
        t = re.search(r"deck_field_t([0-9.]+)\.csv", path).group(1)
        head, f = read_csv(path)
        c = {n: i for i, n in enumerate(head)}
        fluid = f[:, c["kind"]] == 0
        fig, ax = plt.subplots(figsize=(9, 3.4))
        sc = ax.scatter(f[fluid, 0], f[fluid, 1], c=f[fluid, c["p_Pa"]] / 1e3, s=2,
                        cmap="viridis")
        sand = fluid & (f[:, c["phase"]] == 1)
        ax.scatter(f[sand, 0], f[sand, 1], s=1, c="peru", alpha=0.35)
        step = max(1, int(fluid.sum() / 1500))
        q = np.where(fluid)[0][::step]
        ax.quiver(f[q, 0], f[q, 1], f[q, c["u_m_per_s"]], f[q, c["v_m_per_s"]], scale=60,
                  width=0.0015)
        draw_deck(ax, cfg)
        ax.set_aspect("equal")
        ax.set_xlim(-L, 2 * L)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.set_title(f"t = {t} s: pressure (colour), velocity (arrows), sediment (tan)")
        fig.colorbar(sc, ax=ax, label="p [kPa]", shrink=0.8)
        fig.tight_layout()
        fig.savefig(os.path.join(run, f"deck_field_t{t}.png"), dpi=dpi)
        plt.close(fig)

    plot_deck_pressure(run, cfg, dpi)


def plot_deck_pressure(run, cfg, dpi):
    """deck_pressure.png: the probes' pressure along the deck's underside and up its front face,
    averaged over the 1 s before each reporting time (the paper's figures 13-17 show it)."""
    path = os.path.join(run, "probes.csv")
    if not os.path.exists(path):
        return
    with open(path) as f:
        rows = [r for r in csv.DictReader(f) if r["probe"] in ("deck_underside", "deck_front")]
    if not rows:
        return
    times = sorted({float(r["time_s"]) for r in rows})
    report = [t for t in sorted(PAPER) if t <= times[-1] + 1e-9] or [times[-1]]
    fig, (ax, axf) = plt.subplots(1, 2, figsize=(9, 3.2), gridspec_kw={"width_ratios": [3, 1]})
    for k, t in enumerate(report):
        window = [r for r in rows if t - 1 < float(r["time_s"]) <= t + 1e-9 and r["p_Pa"]]
        for probe, axis, coord in (("deck_underside", ax, "x_m"), ("deck_front", axf, "y_m")):
            by = {}
            for r in window:
                if r["probe"] == probe:
                    by.setdefault(float(r[coord]), []).append(float(r["p_Pa"]))
            if not by:
                continue
            c = sorted(by)
            mean = [np.mean(by[v]) / 1e3 for v in c]
            if probe == "deck_underside":
                axis.plot(c, mean, color=f"C{k}", label=f"1 s mean to t = {t:g} s")
            else:
                axis.plot(mean, c, color=f"C{k}")
    ax.set_xlabel("x along the underside [m]")
    ax.set_ylabel("p [kPa]")
    ax.legend(fontsize=8)
    axf.set_xlabel("p [kPa]")
    axf.set_ylabel("y up the front face [m]")
    fig.suptitle("pressure on the deck (probes.csv)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(run, "deck_pressure.png"), dpi=dpi)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
