#!/usr/bin/env python3
"""Plots of a `validate` case folder (build/bin/validate CASE --output DIR calls this at the end).

    plot_validation.py CASE DIR [-q]

Reads the CSV files and summary.json that validate wrote into DIR and writes small PNGs there:
  granular_collapse: deposits.png (final surface of the three columns), runout.png (runout
                     against a with the two scaling laws)
  zech_dambreak:     profiles.png (water surface and bed at each profile time), front.png
  flume_case2:       profiles.png, front.png, trap.png (sand mass in the trap against time) and,
                     with several resolutions, convergence.png (trap mass against dp)
  pipeline_scour:    scour_depth.png (S/D against t with Mao's points), bed_profiles.png
                     (scripts/plot_pipeline_scour.py)
  rough_channel:     profiles.png (the mean velocity profile of each run against the log law),
                     history.png (depth-mean velocity against t, Keulegan's dashed)
"""
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DPI = 100


def read_csv(path):
    """Columns of a CSV file as {name: [float]} (non-numbers become nan), in file order."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    cols = {name: [] for name in rows[0]}
    for row in rows[1:]:
        for name, cell in zip(rows[0], row):
            try:
                cols[name].append(float(cell))
            except ValueError:
                cols[name].append(math.nan)
    return cols


def save(fig, path, quiet):
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    if not quiet:
        print(f"plot_validation: wrote {path} ({os.path.getsize(path) / 1024:.0f} kB)", file=sys.stderr)


def granular(d, quiet):
    summary = json.load(open(os.path.join(d, "summary.json")))
    L0 = summary["L0_m"]
    prof = read_csv(os.path.join(d, "profiles.csv"))
    x = prof["x_m"]
    fig, ax = plt.subplots(figsize=(7, 3.2))
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:red"]
    for k, r in enumerate(summary["results"]):
        a, c = r["a"], colours[k % len(colours)]
        h = prof[f"height_a{a:g}_m"]
        ax.step(x, h, where="mid", color=c, label=f"a = {a:g}: runout {r['runout']:.2f}")
        ax.plot([0, L0, L0], [a * L0, a * L0, 0], color=c, ls=":", lw=1)
        ax.axvline(L0 * (1 + r["runout"]), color=c, ls="--", lw=0.8)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("deposit height [m]")
    ax.set_xlim(0, max(x) if x else 1)
    ax.set_ylim(bottom=0)
    ax.set_title(f"granular collapse: final deposits (dx = {summary['dx_m']:g} m; dotted: initial)",
                 fontsize=9)
    ax.legend(fontsize=8)
    save(fig, os.path.join(d, "deposits.png"), quiet)

    ro = read_csv(os.path.join(d, "runout.csv"))
    fig, ax = plt.subplots(figsize=(5, 3.6))
    amax = max(ro["a"]) * 1.3
    aa = [0.05 * amax * k for k in range(1, 21)]
    lo = [min(1.2 * a, 1.9 * a ** (2 / 3)) for a in aa]
    hi = [max(1.2 * a, 1.9 * a ** (2 / 3)) for a in aa]
    ax.fill_between(aa, lo, hi, color="0.9", label="envelope")
    ax.plot(aa, [1.2 * a for a in aa], "k-", lw=1, label="1.2 a (short columns)")
    ax.plot(aa, [1.9 * a ** (2 / 3) for a in aa], "k--", lw=1, label="1.9 a^(2/3) (tall columns)")
    ax.plot(ro["a"], ro["runout"], "o", color="tab:red", label="SPH")
    ax.set_xlabel("aspect ratio a = H0/L0 [-]")
    ax.set_ylabel("runout (L_inf - L0)/L0 [-]")
    ax.set_title("granular collapse: runout (Lube et al. 2005; Lajeunesse et al. 2005)", fontsize=9)
    ax.legend(fontsize=8)
    save(fig, os.path.join(d, "runout.png"), quiet)


def profiles_plot(run_dir, out_png, title, spec, quiet):
    prof = read_csv(os.path.join(run_dir, "profiles.csv"))
    x = prof["x_m"]
    times = [name[len("surface_t"):-len("s_m")] for name in prof if name.startswith("surface_t")]
    fig, axes = plt.subplots(len(times), 1, figsize=(7, 1.5 + 1.4 * len(times)), sharex=True,
                             squeeze=False)
    bed_top = spec["bed_top_m"]
    water_top = bed_top + spec["h0_m"]
    ymax = water_top * 1.15
    for ax, t in zip(axes[:, 0], times):
        s, b = prof[f"surface_t{t}s_m"], prof[f"bed_t{t}s_m"]
        ax.fill_between(x, spec["floor_y_m"], b, step="mid", color="tan", label="bed (sand top)")
        ax.step(x, s, where="mid", color="tab:blue", lw=1, label="surface (water or sand)")
        ax.plot([0, spec["x_gate_m"], spec["x_gate_m"]], [water_top, water_top, bed_top], "k:",
                lw=0.8, label="initial")
        ax.axhline(bed_top, color="k", ls=":", lw=0.8)
        ax.set_ylim(min(spec["floor_y_m"], spec.get("trap_floor_y_m", 0), 0) - 0.005, ymax)
        ax.set_ylabel("y [m]")
        ax.text(0.99, 0.85, f"t = {t} s", transform=ax.transAxes, ha="right", fontsize=8)
    axes[0, 0].set_title(title, fontsize=9)
    axes[0, 0].legend(fontsize=7, loc="upper center", ncol=3)
    axes[-1, 0].set_xlabel("x [m]")
    axes[-1, 0].set_xlim(0, max(x) if x else 1)
    save(fig, out_png, quiet)


def front_plot(runs, out_png, title, quiet, x_end, arrival=None):
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.axhline(x_end, color="0.3", lw=0.8, ls=":", label=f"flume end x = {x_end:g} m")
    for label, run_dir in runs:
        f = read_csv(os.path.join(run_dir, "front.csv"))
        ax.plot(f["time_s"], f["front_x_m"], label=f"SPH {label}".strip())
    ax.plot(f["time_s"], f["ritter_x_m"], "k--", lw=1, label="Ritter, dry bed")
    if arrival is not None:
        x_trap, t_ref = arrival
        ax.axhline(x_trap, color="0.5", lw=0.8)
        ax.plot([t_ref], [x_trap], "ks", label=f"paper: arrival at the trap, {t_ref:g} s")
    ax.set_ylim(top=x_end * 1.1)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("water front x_f [m]")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=8)
    save(fig, out_png, quiet)


def zech(d, quiet):
    summary = json.load(open(os.path.join(d, "summary.json")))
    spec = summary["run"]
    profiles_plot(d, os.path.join(d, "profiles.png"),
                  f"flat-bed dam break (Spinewine & Zech 2007): dx = {spec['dx_m']:g} m, "
                  f"bins {spec['profile_bin_m']:g} m", spec, quiet)
    front_plot([("", d)], os.path.join(d, "front.png"), "water front against Ritter", quiet,
               spec["profile_x_end_m"])


def flume(d, quiet):
    summary = json.load(open(os.path.join(d, "summary.json")))
    runs = summary["runs"]
    finest = min(runs, key=lambda r: r["dx_m"])
    profiles_plot(os.path.join(d, finest["folder"]), os.path.join(d, "profiles.png"),
                  f"flume case 2: dx = {finest['dx_m']:g} m, bins {finest['profile_bin_m']:g} m",
                  finest, quiet)
    labelled = [(f"dx = {r['dx_m'] * 1000:g} mm", os.path.join(d, r["folder"])) for r in runs]
    front_plot(labelled, os.path.join(d, "front.png"), "flume case 2: water front", quiet,
               finest["profile_x_end_m"],
               arrival=(finest["trap_x_min_m"], finest["arrival_time_reference_s"]))
    fig, ax = plt.subplots(figsize=(5, 3.6))
    for label, run_dir in labelled:
        t = read_csv(os.path.join(run_dir, "trap.csv"))
        ax.plot(t["time_s"], t["trap_mass_kg_per_m"], label=label)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("sand in the trap [kg/m]")
    ax.set_title("flume case 2: eroded sand mass in the trap, M = dx^2 rho_s N_p", fontsize=9)
    ax.legend(fontsize=8)
    save(fig, os.path.join(d, "trap.png"), quiet)
    if len(runs) > 1:
        c = read_csv(os.path.join(d, "convergence.csv"))
        fig, ax = plt.subplots(figsize=(5, 3.6))
        ax.plot([v * 1000 for v in c["dp_m"]], c["trap_mass_kg_per_m"], "o-")
        ax.set_xlabel("particle spacing dp [mm]")
        ax.set_ylabel(f"sand in the trap at t = {max(c['end_time_s']):g} s [kg/m]")
        ax.set_title("flume case 2: trap mass against resolution", fontsize=9)
        save(fig, os.path.join(d, "convergence.png"), quiet)


def pipeline(d, quiet):
    import plot_pipeline_scour  # beside this file

    plot_pipeline_scour.plot([d], d, quiet)


def rough_channel(d, quiet):
    summary = json.load(open(os.path.join(d, "summary.json")))
    runs = summary["results"]
    H, uk = summary["depth_m"], summary["keulegan_velocity_m_per_s"]
    prof = read_csv(os.path.join(d, "profiles.csv"))
    hist = read_csv(os.path.join(d, "history.csv"))
    styles = {"mixing_length": "-", "sps": "--", "none": ":"}
    colours = {}
    for r in runs:
        colours.setdefault(r["depth_over_dx"], f"C{len(colours)}")

    def label(r):
        bed = ", sand bed" if r.get("bed") == "sand" else ""
        return f"H/dx = {r['depth_over_dx']:g}, {r['turbulence']}{bed}"

    fig, ax = plt.subplots(figsize=(5.5, 4))
    for k, r in enumerate(runs):
        z = [z for run, z in zip(prof["run"], prof["z_m"]) if run == k]
        u = [u for run, u in zip(prof["run"], prof["u_m_per_s"]) if run == k]
        ax.plot(u, [v / H for v in z], styles.get(r["turbulence"], "-"),
                marker="s" if r.get("bed") == "sand" else "o", ms=3,
                color=colours[r["depth_over_dx"]], label=label(r))
    ks, us = summary["roughness_m"], summary["friction_velocity_m_per_s"]
    zz = [H * (0.02 + 0.98 * i / 100) for i in range(101)]
    ax.plot([us / 0.41 * math.log(30 * z / ks) for z in zz], [z / H for z in zz], "k-", lw=2,
            alpha=0.35, label="log law u*/0.41 ln(30 z / k_s)")
    ax.axhspan(0.1, 0.6, color="0.9", zorder=0)
    ax.set_xlabel("mean velocity u [m/s]")
    ax.set_ylabel("height above the bed z / H [-]")
    ax.set_title(f"rough channel, H/k_s = {H / ks:.0f}: profiles (band 0.1-0.6 H)", fontsize=9)
    ax.legend(fontsize=6)
    save(fig, os.path.join(d, "profiles.png"), quiet)

    fig, ax = plt.subplots(figsize=(5.5, 3.5))
    for k, r in enumerate(runs):
        t = [t for run, t in zip(hist["run"], hist["t_s"]) if run == k]
        u = [u for run, u in zip(hist["run"], hist["U_m_per_s"]) if run == k]
        ax.plot(t, u, styles.get(r["turbulence"], "-"), color=colours[r["depth_over_dx"]],
                label=label(r))
    ax.axhline(uk, color="k", ls="--", lw=1, label=f"Keulegan {uk:.3f} m/s")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("depth-mean velocity U [m/s]")
    ax.set_title("rough channel: spin-up from rest", fontsize=9)
    ax.legend(fontsize=6)
    save(fig, os.path.join(d, "history.png"), quiet)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("case",
                    choices=["granular_collapse", "zech_dambreak", "flume_case2", "pipeline_scour",
                             "rough_channel"])
    ap.add_argument("dir")
    ap.add_argument("-q", "--quiet", action="store_true")
    args = ap.parse_args()
    {"granular_collapse": granular, "zech_dambreak": zech, "flume_case2": flume,
     "pipeline_scour": pipeline, "rough_channel": rough_channel}[args.case](args.dir, args.quiet)


if __name__ == "__main__":
    sys.exit(main())
