#!/usr/bin/env python3
"""Trend plots of a scour_sweep folder (docs/bridge.md, "Sweeps"), from its sweep.csv:

  SWEEP/scour_vs_hb.png   max scour depth against the opening height hb, one line per rho_s
  SWEEP/scour_vs_rho.png  max scour depth against the sediment density rho_s, one line per hb

One panel per depth column of sweep.csv (each reporting time bridge_scour reached, and the end of
the run): the maximum at that time (solid) and, where sweep.csv has it, its mean over the second
before (dashed, same colour; the steadier figure). Cases that are not "ok" are left out; a sweep
with none gives plots that say so.

usage: plot_sweep.py SWEEP
"""
import csv
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    cols = [c for c in (rows[0].keys() if rows else []) if c.startswith("max_scour_depth_")]
    return rows, cols


def label(col):
    m = re.fullmatch(r"max_scour_depth_t(.+)s_m", col)
    return f"t = {m.group(1)} s" if m else "end of run"


def value(row, col):
    try:
        v = float(row[col])
    except (KeyError, ValueError):
        return math.nan
    return v


def plot(rows, cols, x_key, x_label, line_key, line_label, line_unit, path):
    ok = [r for r in rows if r["status"] == "ok"]
    panels = max(1, len(cols))
    fig, axes = plt.subplots(1, panels, figsize=(4.2 * panels, 3.6), squeeze=False, sharey=True)
    if not ok:
        axes[0][0].text(0.5, 0.5, "no finished case", ha="center", va="center",
                        transform=axes[0][0].transAxes)
    lines = sorted({float(r[line_key]) for r in ok})
    for ax, col in zip(axes[0], cols):
        mean_col = col.replace("max_scour_depth_", "mean_scour_depth_", 1)
        for k, lv in enumerate(lines):
            colour = f"C{k % 10}"
            for c, style, suffix in ((col, "o-", ""), (mean_col, "s--", ", 1 s mean")):
                pts = sorted((float(r[x_key]), 100 * value(r, c)) for r in ok
                             if float(r[line_key]) == lv)
                pts = [p for p in pts if math.isfinite(p[1])]
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], style, color=colour,
                            label=f"{line_label} = {lv:g} {line_unit}{suffix}")
        ax.set_title(label(col))
        ax.set_xlabel(x_label)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("max scour depth [cm]")
    if ok:  # the legend where the most series are (a panel with the 1 s means, if any)
        ax = max(axes[0], key=lambda a: len(a.get_legend_handles_labels()[0]))
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sweep = sys.argv[1]
    rows, cols = read(os.path.join(sweep, "sweep.csv"))
    plot(rows, cols, "hb_m", "opening height hb [m]", "rho_s_kg_per_m3", "rho_s", "kg/m^3",
         os.path.join(sweep, "scour_vs_hb.png"))
    plot(rows, cols, "rho_s_kg_per_m3", "sediment density rho_s [kg/m^3]", "hb_m", "hb", "m",
         os.path.join(sweep, "scour_vs_rho.png"))
    print(f"plot_sweep: {sweep}/scour_vs_hb.png, scour_vs_rho.png")


if __name__ == "__main__":
    main()
