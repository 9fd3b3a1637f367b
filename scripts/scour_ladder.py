#!/usr/bin/env python3
"""The scour of a resolution ladder of bridge_scour runs against the paper (issue 14, section 3).

  scripts/scour_ladder.py RUN_COARSE RUN_MEDIUM RUN_FINE [RUN_FINER ...] [--out DIR]

Each RUN is a bridge_scour folder (summary.json) at a spacing half the previous one's; a run still
going (checkpointed, no summary.json yet) counts up to the time it has reached. For each of
the paper's reporting times (1.8, 5, 10, 15, 20 s) and each scour measure under the deck (the
paper's, x = 0 ... L: the 1 s mean of the maximum and the deepest point of the 1 s time-averaged
bed) it gives the values at every level, the observed order p from the three finest levels that
reached the time, the Richardson estimate and the Grid Convergence Index of the finest level
(Roache 1994; Celik et al. 2008, J. Fluids Eng. 130: Fs = 1.25, band = Fs |f1 - f2| / (r^p - 1)),
side by side with the paper's 0.9, 3.0, 3.8, 3.8, 3.9 cm. Oscillatory convergence (the two
differences of opposite sign) or p outside [0.5, 4] has no defensible order: the band is then the
half-range of the three levels times Fs (stated). Writes DIR/scour_ladder.csv and
DIR/scour_ladder.md (default: the finest run's folder).
"""
import argparse
import csv
import json
import math
import os
import sys

PAPER_CM = {"1.8": 0.9, "5": 3.0, "10": 3.8, "15": 3.8, "20": 3.9}
MEASURES = [("mean_scour_under_deck_m_before_time_s", "1 s mean under the deck"),
            ("time_averaged_scour_under_deck_m_at_time_s", "deepest point of the 1 s mean bed under the deck"),
            ("mean_scour_depth_m_before_time_s", "1 s mean in the window")]
FS = 1.25


def gci(f3, f2, f1, r=2.0):
    """Order, Richardson value and band of the finest f1 from coarse f3, medium f2 (same unit)."""
    e21, e32 = f1 - f2, f2 - f3
    if e21 == 0.0:
        return None, f1, 0.0, "converged to the digits"
    if e32 == 0.0 or e21 * e32 < 0.0:
        return None, None, FS * (max(f1, f2, f3) - min(f1, f2, f3)) / 2, "oscillatory: Fs x half-range"
    p = math.log(abs(e32 / e21)) / math.log(r)
    if not 0.5 <= p <= 4.0:
        return p, None, FS * (max(f1, f2, f3) - min(f1, f2, f3)) / 2, "p outside [0.5, 4]: Fs x half-range"
    return p, f1 + e21 / (r ** p - 1.0), FS * abs(e21) / (r ** p - 1.0), "monotone"


def load_level(run):
    """A run's summary.json; for a run still going (checkpointed, no summary yet), the 1 s means
    of its scour_history.csv up to the time it reached, as bridge_scour computes them (the mean
    of the finite samples in [t - 1 s, t]), with the spacing, particles and cost from run.json."""
    path = os.path.join(run, "summary.json")
    if os.path.exists(path):
        return json.load(open(path))
    hist, meta = os.path.join(run, "scour_history.csv"), os.path.join(run, "run.json")
    if not (os.path.exists(hist) and os.path.exists(meta)):
        sys.exit(f"scour_ladder: {run}: neither summary.json nor scour_history.csv and run.json "
                 "(a bridge_scour run folder?)")
    rows = list(csv.DictReader(open(hist)))
    times = [float(r["time_s"]) for r in rows]
    cfg = json.load(open(meta))
    reached = times[-1] if times else 0.0
    s = {"dx_m": cfg["config"]["discretisation"]["dx"], "particles": cfg.get("particles", "?"),
         "reached_s": reached}
    for key, col in (("mean_scour_under_deck_m_before_time_s", "max_scour_under_deck_m"),
                     ("mean_scour_depth_m_before_time_s", "max_scour_m")):
        s[key] = {}
        for t in PAPER_CM:
            if reached < float(t) - 1e-9:
                continue
            v = [float(r[col]) for r, tr in zip(rows, times) if float(t) - 1.0 - 1e-9 <= tr <= float(t) + 1e-9]
            v = [x for x in v if math.isfinite(x)]  # as bridge_scour's mean_before
            if v:
                s[key][t] = sum(v) / len(v)
    return s


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+", help="bridge_scour run folders, coarse to fine")
    ap.add_argument("--out", default="", help="folder of the table (default: the finest run's)")
    args = ap.parse_args()
    if len(args.runs) < 3:
        sys.exit("scour_ladder: need at least 3 runs, coarse to fine")
    levels = [(s.get("dx_m"), s) for s in map(load_level, args.runs)]
    for (a, _), (b, _) in zip(levels, levels[1:]):
        if not (a and b and abs(a / b - 2.0) < 0.01):
            sys.exit(f"scour_ladder: spacings must halve level to level (got {a} then {b} m)")
    out = args.out or args.runs[-1]
    os.makedirs(out, exist_ok=True)
    head = ["measure", "time_s", "paper_cm"] + [f"dx_{100 * d:g}cm" for d, _ in levels] + [
        "order_p", "richardson_cm", "gci_band_cm", "note"]
    rows, md = [], []
    md.append("| t [s] | paper [cm] | " + " | ".join(f"dx = {100 * d:g} cm" for d, _ in levels) +
              " | p | Richardson [cm] | finest +/- GCI [cm] |")
    md.append("|---" * (len(levels) + 5) + "|")
    for key, label in MEASURES:
        md.append(f"| **{label}** |" + " |" * (len(levels) + 4))
        for t, paper in PAPER_CM.items():
            vals = [s.get(key, {}).get(t) for _, s in levels]
            have = [(i, 100 * v) for i, v in enumerate(vals) if v is not None]
            p = rich = band = None
            note = "fewer than 3 levels reached this time"
            if len(have) >= 3 and have[-1][0] - have[-3][0] == 2:
                p, rich, band, note = gci(have[-3][1], have[-2][1], have[-1][1])
            cells = ["" if v is None else f"{100 * v:.2f}" for v in vals]
            rows.append([label, t, paper] + cells + [
                "" if p is None else f"{p:.2f}", "" if rich is None else f"{rich:.2f}",
                "" if band is None else f"{band:.2f}", note])
            fin = f"{have[-1][1]:.2f} +/- {band:.2f}" if band is not None else "-"
            md.append(f"| {t} | {paper} | " + " | ".join(c or "-" for c in cells) +
                      f" | {'-' if p is None else f'{p:.2f}'} | {'-' if rich is None else f'{rich:.2f}'}"
                      f" | {fin} |")
    cost = " / ".join(f"{s['wall_time_per_simulated_second_s']:.0f}" if "wall_time_per_simulated_second_s" in s
                      else "-" for _, s in levels)
    md.append("")
    md.append(f"Cost, wall s per simulated s (coarse to fine): {cost}; particles: "
              + " / ".join(str(s.get("particles", "?")) for _, s in levels))
    for (d, s), run in zip(levels, args.runs):
        if "reached_s" in s:
            md.append(f"(dx = {100 * d:g} cm: {run} still running, at t = {s['reached_s']:g} s; its 1 s "
                      "means from scour_history.csv, its deepest point of the mean bed not yet written)")
    with open(os.path.join(out, "scour_ladder.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(head)
        w.writerows(rows)
    with open(os.path.join(out, "scour_ladder.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
