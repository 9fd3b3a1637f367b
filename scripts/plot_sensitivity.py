#!/usr/bin/env python3
"""The bridge-scour sensitivity table as a plot (issue 14, docs/bridge.md "Model choices, measured").

One panel per reporting time (1.8, 5, 10 s): each row of scripts/bridge_sensitivity.py on its own
line, the 1 s mean of the maximum scour under the deck (x = 0 ... L, the paper's measure; filled
marker) and the deepest point of the bed averaged over that second (open marker), one colour per
study folder (e.g. dx = 4 cm and dx = 2 cm). The paper's value is the dashed line; the band around
each study's default row is the difference two single runs can show by chance (--band, cm; by
default 0.25 / 2.8 / 2.8 cm, two standard deviations of the difference of two runs of one row at
dx = 4 cm, docs/bridge.md "What one run is worth"; given once it holds for every study, given once
per study it is each study's, in order): a row outside it moved the scour. A row run as
an ensemble (folders ROW_m1 ... ROW_mN, --members) is plotted as the members' mean with their
standard deviation as error bars.

  scripts/plot_sensitivity.py out/sensitivity_dx4:"dx = 4 cm" out/sensitivity_dx2:"dx = 2 cm" \
      --band 0.25,2.8,2.8 --band 3.8,2.8,2.8 --out sensitivity.png

A study folder's label defaults to "dx = X cm (build)" from its rows' summary.json.
"""
import argparse
import glob
import json
import os
import re
import sys
import textwrap

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bridge_sensitivity import KEYS, REPORT, ROWS, mean_std

PAPER_CM = {"1.8": 0.9, "5": 3.0, "10": 3.8}  # Nguyen, Do & Cosson, under the deck (its fig. 18)
BAND_CM = "0.25,2.8,2.8"
COLOURS = ["tab:blue", "tab:red", "tab:green", "tab:purple", "tab:orange"]


def row_values(folder, name):
    """{key: {time: [cm per member]}} of one row (one run or an ensemble), None if not run."""
    paths = [os.path.join(folder, name, "summary.json")]
    if not os.path.exists(paths[0]):
        paths = sorted(p for p in glob.glob(os.path.join(folder, name + "_m*", "summary.json"))
                       if re.fullmatch(re.escape(name) + r"_m\d+", os.path.basename(os.path.dirname(p))))
    if not paths:
        return None, None
    out = {k: {t: [] for t in REPORT} for k in KEYS[:2]}
    summary = None
    for p in paths:
        with open(p) as f:
            summary = json.load(f)
        for k in out:
            for t in REPORT:
                v = summary.get(k, {}).get(t)
                if v is not None:
                    out[k][t].append(100.0 * v)
    return out, summary


def read_study(spec):
    """(label, {row: values}) of a study folder; ValueError if it is missing or has no row yet."""
    folder, _, label = (spec, "", "") if os.path.isdir(spec) else spec.partition(":")
    if not os.path.isdir(folder):
        raise ValueError(f"{folder}: no such study folder")
    rows, summary = {}, None
    for name, _, _ in ROWS:
        vals, s = row_values(folder, name)
        if vals is not None:
            rows[name], summary = vals, s
    if not rows:
        raise ValueError(f"{folder}: no row has a summary.json yet")
    if not label:
        label = f"dx = {100.0 * summary.get('dx_m', float('nan')):g} cm"
        build = summary.get("git_hash", "")
        label += f" ({build[:7]})" if build else ""
    return label, rows


def band_cm(text=BAND_CM):
    """The band's half-widths [cm] at the reporting times, from "a,b,c"; ValueError on bad input."""
    try:
        band = [float(v) for v in text.split(",")]
    except ValueError:
        band = []
    if len(band) != len(REPORT) or any(not b >= 0 for b in band):
        raise ValueError(f"--band {text}: give {len(REPORT)} half-widths >= 0 [cm], comma-separated")
    return band


def study_bands(texts, n):
    """One band per study from the --band values: none (the default), one (for all) or n;
    ValueError otherwise."""
    texts = texts or [BAND_CM]
    if len(texts) not in (1, n):
        raise ValueError(f"--band given {len(texts)} times for {n} "
                 f"{'study' if n == 1 else 'studies'}: give it once "
                 "(every study) or once per study")
    bands = [band_cm(t) for t in texts]
    return bands * n if len(bands) == 1 else bands


def default_spans(studies, bands):
    """The band drawn around each study's default row: (study, time, low, high) [cm]."""
    spans = []
    for j, (_, rows) in enumerate(studies):
        for t, b in zip(REPORT, bands[j]):
            d, _ = mean_std(rows.get("default", {}).get(KEYS[0], {}).get(t, []))
            if d is not None and b > 0:
                spans.append((j, t, d - b, d + b))
    return spans


def plot(studies, out, bands):
    import matplotlib  # here, not at the top: bad input is refused without the slow import

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = [r[0] for r in ROWS if any(r[0] in rows for _, rows in studies)]
    labels = {r[0]: r[1] for r in ROWS}
    y = {n: len(names) - 1 - i for i, n in enumerate(names)}
    height = max(3.5, 0.45 * len(names) + 1.8)  # [in]
    fig, axes = plt.subplots(1, len(REPORT), figsize=(13, height), sharey=True)
    for j, t, lo, hi in default_spans(studies, bands):
        axes[REPORT.index(t)].axvspan(lo, hi, color=COLOURS[j % len(COLOURS)], alpha=0.10, lw=0)
    shift = 0.32 / (len(studies) - 1) if len(studies) > 1 else 0.0
    for j, (label, rows) in enumerate(studies):
        c = COLOURS[j % len(COLOURS)]
        dy = (len(studies) - 1) / 2.0 * shift - j * shift
        for ax, t in zip(axes, REPORT):
            for n, vals in rows.items():
                m, sd = mean_std(vals[KEYS[0]][t])
                if m is None:
                    continue
                ax.errorbar(m, y[n] + dy, xerr=sd, fmt="o", color=c, ms=5, capsize=2,
                            label=label if (n == "default" and t == REPORT[0]) else None)
                p, _ = mean_std(vals[KEYS[1]][t])
                if p is not None:
                    ax.plot(p, y[n] + dy, "o", mfc="none", color=c, ms=5)
    for ax, t in zip(axes, REPORT):
        ax.axvline(PAPER_CM[t], color="k", ls="--", lw=1)
        ax.set_title(f"t = {t} s (paper {PAPER_CM[t]} cm, dashed)", fontsize=10)
        ax.set_xlabel("scour under the deck [cm]")
        ax.grid(axis="x", alpha=0.3)
    axes[0].set_yticks([y[n] for n in names])
    axes[0].set_yticklabels([textwrap.fill(labels[n], 40) for n in names], fontsize=7)
    axes[0].set_ylim(-0.7, len(names) - 0.3)
    axes[0].plot([], [], "o", color="grey", label="1 s mean")
    axes[0].plot([], [], "o", mfc="none", color="grey", label="deepest point of the 1 s mean bed")
    axes[0].fill_between([], [], color="grey", alpha=0.15,
                         label="default +- the difference of two single runs by chance")
    if any(len(v[KEYS[0]][REPORT[-1]]) > 1 for _, rows in studies for v in rows.values()):
        axes[0].errorbar([], [], xerr=[], fmt="none", color="grey", capsize=2,
                         label="error bar: standard deviation over an ensemble's members")
    fig.legend(loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.suptitle("Bridge scour, one model choice at a time (near field, hb = 0.5 m, "
                 "rho_s = 1800 kg/m^3)", fontsize=11)
    fig.tight_layout(rect=(0, 0.75 / height, 1, 1 - 0.3 / height))
    fig.savefig(out, dpi=80)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("studies", nargs="+", help="study folders (bridge_sensitivity.py --out), each as DIR or DIR:LABEL")
    p.add_argument("--out", required=True, help="PNG to write")
    p.add_argument("--band", action="append",
                   help="half-widths [cm] of the band around the default at 1.8, 5, 10 s, once for every "
                        f"study or once per study in order (default {BAND_CM})")
    args = p.parse_args()
    try:
        bands = study_bands(args.band, len(args.studies))
        studies = [read_study(s) for s in args.studies]
    except ValueError as e:
        sys.exit(f"plot_sensitivity: {e}")
    plot(studies, args.out, bands)
    print(f"plot_sensitivity: wrote {args.out} ({len(studies)} {'study' if len(studies) == 1 else 'studies'})")


if __name__ == "__main__":
    main()
