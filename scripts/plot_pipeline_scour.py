#!/usr/bin/env python3
"""Plots of a `validate pipeline_scour` folder against Mao's (1986) data.

    plot_pipeline_scour.py DIR [DIR ...] [--png-dir OUT] [-q]

Reads DIR/scour_history.csv, DIR/bed_profiles.csv and DIR/summary.json (one DIR per resolution;
plot_validation.py calls this with one) and Mao's digitised data from the repository's
data/reference/, and writes two small PNGs into OUT (default: the first DIR):
  scour_depth.png  S/D against t, each run and Mao's points
  bed_profiles.png the bed around the pipe at 11, 18 and 25 s (or the run's end), each run and
                   Mao's profile
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_validation import read_csv, save  # noqa: E402

REFERENCE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "reference")


def read_points(path, columns):
    """Rows of numbers of a comma-separated data file, '#' lines skipped; [] if it is missing."""
    if not os.path.exists(path):
        return []
    rows = []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        cells = [float(c) for c in line.replace(",", " ").split()]
        if len(cells) >= columns:
            rows.append(cells[:columns])
    return rows


def label(summary):
    return f"SPH dx = {summary['dx_m'] * 1000:g} mm"


def plot(dirs, out, quiet):
    runs = [(d, json.load(open(os.path.join(d, "summary.json")))) for d in dirs]
    D = runs[0][1]["pipe_diameter_m"]
    curve = sorted(read_points(os.path.join(REFERENCE, "mao1986_pipeline_scour_depth_vs_time.txt"), 2))
    profiles = read_points(os.path.join(REFERENCE, "mao1986_pipeline_scour_bed_profiles.txt"), 3)

    fig, ax = plt.subplots(figsize=(6, 3.4))
    if curve:
        ax.plot([c[0] for c in curve], [c[1] for c in curve], "ko", ms=3.5, label="Mao (1986)")
    for d, s in runs:
        h = read_csv(os.path.join(d, "scour_history.csv"))
        ax.plot(h["time_s"], h["scour_over_D"], lw=1.2, label=label(s))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("S / D")
    ax.set_xlim(0, max(30.0, max(s["end_time_s"] for _, s in runs)))
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Scour depth below the pipe (D = %g m)" % D, fontsize=9)
    save(fig, os.path.join(out, "scour_depth.png"), quiet)

    times = [q["time_s"] for q in runs[0][1]["at_times"]]
    fig, axes = plt.subplots(len(times), 1, figsize=(6, 1.9 * len(times) + 0.4), sharex=True,
                             squeeze=False)
    for ax, t in zip(axes[:, 0], times):
        pts = sorted((p[1], p[2]) for p in profiles if abs(p[0] - t) < 1e-9)
        if pts:
            ax.plot([p[0] / D for p in pts], [p[1] / D for p in pts], "ko", ms=3, label="Mao (1986)")
        for d, s in runs:
            prof = read_csv(os.path.join(d, "bed_profiles.csv"))
            key = f"bed_t{t:g}s_m"
            if key in prof:
                ax.plot([x / D for x in prof["x_m"]], [y / D for y in prof[key]], lw=1.2,
                        label=label(s))
        circle = plt.Circle((0, 0), 0.5, color="0.6", zorder=3)
        ax.add_patch(circle)
        ax.axhline(-0.5, color="0.7", lw=0.8, ls="--")
        ax.set_xlim(-4, 6)
        ax.set_ylim(-2.0, 0.8)
        ax.set_aspect("equal")
        ax.set_ylabel("y / D")
        ax.text(0.01, 0.9, f"t = {t:g} s", transform=ax.transAxes, fontsize=8, va="top")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=7, loc="upper right")
    axes[-1, 0].set_xlabel("x / D")
    save(fig, os.path.join(out, "bed_profiles.png"), quiet)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--png-dir", default=None)
    ap.add_argument("-q", "--quiet", action="store_true")
    args = ap.parse_args()
    plot(args.dirs, args.png_dir or args.dirs[0], args.quiet)
    return 0


if __name__ == "__main__":
    sys.exit(main())
