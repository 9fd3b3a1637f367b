#!/usr/bin/env python3
"""Trend plots of a scour_sweep folder (docs/bridge.md, "Sweeps"), from its sweep.csv:

  SWEEP/scour_vs_hb.png   max scour depth against the opening height hb, one line per rho_s
  SWEEP/scour_vs_rho.png  max scour depth against the sediment density rho_s, one line per hb
  SWEEP/scour_vs_NAME.png for each further axis with numeric values ([[axes]] of the sweep file,
                          listed in sweep.json; NAME the key's last part), one line per value of
                          the other axes (lines of the hb and rho_s plots also split by them)

The scour under the deck (x = 0 ... L, the paper's measure), one panel per reporting time
bridge_scour reached: the maximum at that time (solid), its mean over the second before (dashed,
same colour; the steadier figure) and the deepest point of the bed averaged over that second
(dotted). A sweep.csv of an earlier version (no under-deck columns) gives the window's maximum and
its mean, and the end of the run. Cases that are not "ok" are left out; a sweep with none gives
plots that say so. An ensemble sweep (ensemble.csv beside sweep.csv) plots each series' mean over
the members, with their standard deviation as error bars.

usage: plot_sweep.py SWEEP
"""
import csv
import json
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
    keys = list(rows[0].keys()) if rows else []
    deck = [c for c in keys if c.startswith("under_deck_max_scour_")]
    cols = deck or [c for c in keys if c.startswith("max_scour_depth_")]
    return rows, cols


# The series of a panel: its column's maximum, then (column prefix, style, legend suffix).
SERIES = {"under_deck_max_scour_": (("under_deck_mean_scour_", "s--", ", 1 s mean"),
                                    ("under_deck_time_averaged_scour_", "^:", ", mean bed")),
          "max_scour_depth_": (("mean_scour_depth_", "s--", ", 1 s mean"),)}


def label(col):
    m = re.fullmatch(r"(?:max_scour_depth|under_deck_max_scour)_t(.+)s_m", col)
    return f"t = {m.group(1)} s" if m else "end of run"


def value(row, col):
    try:
        v = float(row[col])
    except (KeyError, ValueError):
        return math.nan
    return v


def ensemble_rows(sweep, axes):
    """ensemble.csv as rows shaped like sweep.csv's (column = the mean, column_err = the std)."""
    path = os.path.join(sweep, "ensemble.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    out = []
    for r in rows:
        o = {"hb_m": r["hb_m"], "rho_s_kg_per_m3": r["rho_s_kg_per_m3"],
             "status": "ok" if int(r["members_ok"]) > 0 else "failed"}
        for k, v in r.items():
            if k in axes:
                o[k] = v
            elif k.endswith("_mean"):
                o[k[:-5]] = v
            elif k.endswith("_std"):
                o[k[:-4] + "_err"] = v
        out.append(o)
    return out


def sort_key(v):
    """Numbers in numeric order, anything else after them by its text."""
    try:
        return (0, float(v), "")
    except ValueError:
        return (1, 0.0, v)


def plot(rows, cols, x_key, x_label, lines_by, path):
    """lines_by: (column, name, unit) of each axis whose values split the lines."""
    ok = [r for r in rows if r["status"] == "ok"]
    panels = max(1, len(cols))
    fig, axes = plt.subplots(1, panels, figsize=(4.2 * panels, 3.6), squeeze=False, sharey=True)
    if not ok:
        axes[0][0].text(0.5, 0.5, "no finished case", ha="center", va="center",
                        transform=axes[0][0].transAxes)
    line_of = lambda r: tuple(r.get(c, "") for c, _, _ in lines_by)  # noqa: E731
    lines = sorted({line_of(r) for r in ok}, key=lambda t: [sort_key(v) for v in t])
    # Only the axes that take more than one value among the lines go into the legend.
    shown = [i for i in range(len(lines_by)) if len({ln[i] for ln in lines}) > 1] or [0]
    name = lambda ln: ", ".join(  # noqa: E731
        f"{lines_by[i][1]} = {ln[i]}{(' ' + lines_by[i][2]) if lines_by[i][2] else ''}"
        for i in shown)
    prefix = "max_scour_depth_"
    for ax, col in zip(axes[0], cols):
        prefix = next(p for p in SERIES if col.startswith(p))
        series = [(col, "o-", "")] + [(col.replace(prefix, other, 1), style, suffix)
                                      for other, style, suffix in SERIES[prefix]]
        for k, lv in enumerate(lines):
            colour = f"C{k % 10}"
            for c, style, suffix in series:
                pts = sorted((float(r[x_key]), 100 * value(r, c), 100 * value(r, c + "_err"))
                             for r in ok if line_of(r) == lv)
                pts = [p for p in pts if math.isfinite(p[1])]
                if pts:
                    err = [p[2] if math.isfinite(p[2]) else 0 for p in pts]
                    ax.errorbar([p[0] for p in pts], [p[1] for p in pts],
                                yerr=err if any(err) else None, fmt=style, color=colour,
                                capsize=3, label=f"{name(lv)}{suffix}")
        ax.set_title(label(col))
        ax.set_xlabel(x_label)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("max scour depth under the deck [cm]" if prefix != "max_scour_depth_"
                          else "max scour depth [cm]")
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
    axes = []  # the further axes' keys, from sweep.json (absent in earlier versions)
    try:
        with open(os.path.join(sweep, "sweep.json")) as f:
            axes = [a["key"] for a in json.load(f).get("axes", [])]
    except (OSError, ValueError, KeyError, TypeError):
        pass
    ens = ensemble_rows(sweep, axes)
    if ens is not None:  # one point per (hb, rho_s, axes): the members' mean, spread as bars
        rows = ens
    further = [(k, k.rsplit(".", 1)[-1], "") for k in axes]
    hb = ("hb_m", "hb", "m")
    rho = ("rho_s_kg_per_m3", "rho_s", "kg/m^3")
    written = ["scour_vs_hb.png", "scour_vs_rho.png"]
    plot(rows, cols, "hb_m", "opening height hb [m]", [rho] + further,
         os.path.join(sweep, written[0]))
    plot(rows, cols, "rho_s_kg_per_m3", "sediment density rho_s [kg/m^3]", [hb] + further,
         os.path.join(sweep, written[1]))
    for k, short, _ in further:
        if not all(sort_key(r.get(k, ""))[0] == 0 for r in rows):
            continue  # strings (a model choice): the lines of the other plots show them
        others = [a for a in further if a[0] != k]
        written.append(f"scour_vs_{short}.png")
        plot(rows, cols, k, k, [hb, rho] + others, os.path.join(sweep, written[-1]))
    print(f"plot_sweep: {sweep}/" + ", ".join(written))


if __name__ == "__main__":
    main()
