#!/usr/bin/env python3
"""The bridge-scour sensitivity table (issue 14, docs/bridge.md "Model choices, measured").

Runs the near-field scene (configs/bridge_scour_nearfield.toml, hb = 0.5 m, rho_s = 1800 kg/m^3)
once per row, each row one change against the default, and writes the table of the 1 s mean
scour at the paper's reporting times and the deepest point of the 1 s time-averaged bed, under
the deck (x = 0 ... L, the paper's measure) and in the whole window, with each run's wall time.

  scripts/bridge_sensitivity.py --bin build/bin --inflow RUN/section.csv --dx 0.04 \
      --end 10 --out out/sensitivity_dx4 [--jobs 2] [--rows default,cap_1e4]

--members N runs each row as an ensemble of N (initial positions moved by a seeded offset of
1e-3 dx, seeds 1 ... N, as scour_sweep --ensemble does; folders ROW_mK) and adds a line of the
members' mean +- sample standard deviation per row.

--inflow is the section a full run recorded (bridge_scour --record-section -6). Rows whose
folder holds a summary.json are not run again; a row with a checkpoint resumes (--resume), so a
stopped study continues where it stopped. --jobs runs that many rows at once on one thread each
(on 2 cores two 1-thread runs do more work per hour than one 2-thread run). Writes
OUT/sensitivity.csv and OUT/sensitivity.md (the table for docs/bridge.md) of the rows asked for,
and OUT/sensitivity.png of every row in OUT (scripts/plot_sensitivity.py, which also sets two
studies side by side).
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

REPORT = ["1.8", "5", "10"]
IMPLICIT = 'numerics.viscous_integration="implicit_excess"'
# summary.json's scour measures, by reporting time: under the deck, then in the window
KEYS = ("mean_scour_under_deck_m_before_time_s", "time_averaged_scour_under_deck_m_at_time_s",
        "mean_scour_depth_m_before_time_s", "time_averaged_scour_depth_m_at_time_s")

# name, what changes (for the table), --set overrides
ROWS = [
    ("default", "default (plane strain, cap 2e3 Pa s, floor 0.5 dx, Vand at 0.5, deck 0.3 m)", []),
    ("pore_highest", "pore-pressure surface: highest grain (the earlier model)",
     ['numerics.pore_surface="highest"']),
    ("dp_compression_cone", "Drucker-Prager matching: compression cone",
     ['phases.sand.dp_matching="compression_cone"']),
    ("dp_mohr_coulomb", "Drucker-Prager matching: Mohr-Coulomb (inscribed)",
     ['phases.sand.dp_matching="mohr_coulomb"']),
    ("paper_literal", "paper-literal: compression cone on J1 = 3p', HBP as printed",
     ['phases.sand.dp_matching="compression_cone"', 'phases.sand.dp_pressure="trace"',
      'phases.sand.hbp_convention="paper"']),
    ("cap_1e4", "viscosity cap 1e4 Pa s (implicit_excess)",
     ["phases.sand.viscosity_cap=1e4", IMPLICIT]),
    ("cap_1e5", "viscosity cap 1e5 Pa s (implicit_excess)",
     ["phases.sand.viscosity_cap=1e5", IMPLICIT]),
    ("floor_0", "effective-pressure floor 0", ["phases.sand.effective_pressure_floor=0"]),
    ("floor_2", "effective-pressure floor 2 dx", ["phases.sand.effective_pressure_floor=2"]),
    ("suspension_off", "suspension off (no Vand viscosity)",
     ['phases.sand.suspension_viscosity="none"']),
    ("fraction_0.3", "suspension below a sediment fraction of 0.3",
     ["phases.sand.suspension_fraction=0.3"]),
    ("fraction_0.7", "suspension below a sediment fraction of 0.7",
     ["phases.sand.suspension_fraction=0.7"]),
    ("deck_0.1", "deck thickness 0.1 m", ["bridge.deck_thickness=0.1"]),
    ("deck_0.2", "deck thickness 0.2 m", ["bridge.deck_thickness=0.2"]),
    ("deck_0.1_fast", "deck thickness 0.1 m, leapfrog + implicit_excess (issue 15's speed options)",
     ["bridge.deck_thickness=0.1", 'numerics.integrator="leapfrog"', IMPLICIT]),
    ("downstream_12", "downstream length 12 m (no end-wall reflection at the deck by 10 s)",
     ["bridge.downstream_length=12.0"]),
    ("shields", "Shields surface-erosion threshold (d50 1.5 mm, Soulsby-Whitehouse)",
     ['phases.sand.erosion_threshold="shields"']),
]


def run_row(args, name, sets):
    folder = os.path.join(args.out, name)
    if os.path.exists(os.path.join(folder, "summary.json")):
        return name, "done before"
    cmd = [os.path.join(args.bin, "bridge_scour"), "--config", args.config, "--output", folder,
           "--threads", str(args.threads), "--quiet", "--set", f"discretisation.dx={args.dx}",
           "--set", f"time.end={args.end}", "--set", "output.snapshots=false",
           "--set", f'bridge.inflow="{os.path.abspath(args.inflow)}"',
           "--set", "checkpoint.wall_interval=600"]
    for s in sets:
        cmd += ["--set", s]
    ckpt = os.path.join(folder, "checkpoints")
    if os.path.isdir(ckpt) and any(f.endswith(".bin") for f in os.listdir(ckpt)):
        cmd.append("--resume")
    elif os.path.isdir(folder):
        cmd.append("--overwrite")
    t0 = time.time()
    with open(os.path.join(args.out, name + ".log"), "w") as log:
        rc = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT)
    return name, f"rc {rc} after {(time.time() - t0) / 60:.1f} min"


PERTURBATION = 1e-3  # of dx, as scour_sweep's ensembles


def member_rows(rows, members):
    """Each row as `members` runs differing by the perturbation seed only (one row when 1)."""
    if members <= 1:
        return rows
    return [(f"{name}_m{m}", f"{change}, member {m}",
             sets + [f"discretisation.perturbation={PERTURBATION}", f"discretisation.perturbation_seed={m}"])
            for name, change, sets in rows for m in range(1, members + 1)]


def cm(v):
    return "" if v is None else f"{100 * v:.2f}"


def mean_std(vals):
    """Mean and sample standard deviation of the known values (None where there are too few)."""
    vals = [v for v in vals if v is not None]
    if not vals:
        return None, None
    return statistics.mean(vals), statistics.stdev(vals) if len(vals) > 1 else None


def ensemble_lines(args, rows, members):
    """Mean +- std over each row's members, in the table's columns."""
    lines = []
    for name, change, _ in rows:
        runs = [os.path.join(args.out, f"{name}_m{m}", "summary.json") for m in range(1, members + 1)]
        runs = [json.load(open(r)) for r in runs if os.path.exists(r)]
        if not runs:
            continue
        cells = []
        for key in KEYS:
            parts = []
            for t in REPORT:
                mean, std = mean_std([s.get(key, {}).get(t) for s in runs])
                parts.append("-" if mean is None else
                             f"{100 * mean:.2f} +- {100 * std:.2f}" if std is not None else f"{100 * mean:.2f}")
            cells.append(" / ".join(parts))
        wall = sum(run_wall(s) for s in runs) / len(runs)
        lines.append(f"| {change}: mean +- std of {len(runs)} members | " + " | ".join(cells) +
                     f" | {wall / 60:.1f} |")
    return lines


def run_wall(s):
    """[s] The whole run's wall time: all its legs (wall_time_total_s), or where a leg resumed
    from a checkpoint without that record (an earlier build's), the last leg's (wall_time_s)."""
    total = s.get("wall_time_total_s")
    return total if total is not None else s.get("wall_time_s", 0.0)


def wall_cell(s):
    """The run's wall time [min]; a run resumed from a checkpoint that has no record of the
    earlier legs' wall time has its last leg's only, so say which leg; a run beyond the last
    reporting time says where it ended."""
    text = f"{run_wall(s) / 60:.1f}"
    notes = []
    t0 = s.get("resumed_from_time_s") or 0.0
    if t0 > 0 and s.get("wall_time_total_s") is None:
        notes.append(f"the leg from {t0:.1f} s after a resume, "
                     f"{s.get('wall_time_per_simulated_second_s', 0.0):.0f} s per simulated s")
    end = s.get("end_time_s")
    if end is not None and end > float(REPORT[-1]) * (1 + 1e-9):
        notes.append(f"to {end:g} s")
    return text + (f" ({'; '.join(notes)})" if notes else "")


def table(args, rows, members=1):
    base_rows = rows
    rows = member_rows(rows, members)
    out_csv, lines = [], []
    head = ["row", "change"]
    for where in ("deck", "window"):
        head += [f"mean_{where}_{t}_cm" for t in REPORT] + [f"profile_{where}_{t}_cm" for t in REPORT]
    head += ["particles", "steps", "wall_min", "wall_s_per_sim_s", "removed"]
    lines.append("| change | under the deck: 1 s means at 1.8 / 5 / 10 s [cm] | under the deck: "
                 "deepest point of the 1 s mean bed [cm] | window: 1 s means [cm] | window: "
                 "deepest point of the 1 s mean bed [cm] | wall [min] |")
    lines.append("|---|---|---|---|---|---|")
    for name, change, _ in rows:
        path = os.path.join(args.out, name, "summary.json")
        if not os.path.exists(path):
            continue
        s = json.load(open(path))
        rec = [name, change]
        cells = []
        # CSV and table in the same order: deck means, deck profiles, window means, window profiles
        for key in KEYS:
            vals = [s.get(key, {}).get(t) for t in REPORT]
            rec += [cm(v) for v in vals]
            cells.append(" / ".join(cm(v) or "-" for v in vals))
        wall = run_wall(s)
        rec += [s.get("particles", ""), s.get("steps", ""), f"{wall / 60:.1f}",
                f"{s.get('wall_time_per_simulated_second_s', 0.0):.0f}",
                s.get("particles_removed", "")]
        out_csv.append(rec)
        lines.append(f"| {change} | " + " | ".join(cells) + f" | {wall_cell(s)} |")
    if members > 1:
        lines += ensemble_lines(args, base_rows, members)
    with open(os.path.join(args.out, "sensitivity.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(head)
        w.writerows(out_csv)
    with open(os.path.join(args.out, "sensitivity.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--bin", default="build/bin", help="folder of bridge_scour")
    p.add_argument("--config", default="configs/bridge_scour_nearfield.toml")
    p.add_argument("--inflow", required=True, help="section.csv of a full run (--record-section)")
    p.add_argument("--dx", type=float, default=0.04, help="particle spacing [m]")
    p.add_argument("--end", type=float, default=10.0, help="end time [s]")
    p.add_argument("--out", required=True, help="study folder")
    p.add_argument("--jobs", type=int, default=2, help="rows run at once")
    p.add_argument("--threads", type=int, default=1, help="OpenMP threads per row")
    p.add_argument("--rows", default="", help="comma-separated row names, run in this order (default: all)")
    p.add_argument("--members", type=int, default=1,
                   help="ensemble members per row (seeded initial offsets of 1e-3 dx); default 1")
    p.add_argument("--table-only", action="store_true", help="only collect the table")
    args = p.parse_args()
    if not 1 <= args.members <= 100:
        sys.exit(f"bridge_sensitivity: --members {args.members}: allowed 1 ... 100")
    if not os.path.exists(args.inflow):
        sys.exit(f"bridge_sensitivity: --inflow {args.inflow}: no such file")
    names = [n for n in args.rows.split(",") if n]
    known = {r[0] for r in ROWS}
    for n in names:
        if n not in known:
            sys.exit(f"bridge_sensitivity: --rows: unknown row '{n}' (known: {', '.join(sorted(known))})")
    by_name = {r[0]: r for r in ROWS}
    rows = [by_name[n] for n in names] if names else ROWS  # in the order given
    os.makedirs(args.out, exist_ok=True)
    if not args.table_only:
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            for name, status in pool.map(lambda r: run_row(args, r[0], r[2]),
                                         member_rows(rows, args.members)):
                print(f"bridge_sensitivity: {name}: {status}", flush=True)
    table(args, rows, args.members)
    plot_study(args.out)


def plot_study(out):
    """OUT/sensitivity.png: every row of the study folder, by scripts/plot_sensitivity.py."""
    import plot_sensitivity

    png = os.path.join(out, "sensitivity.png")
    try:
        plot_sensitivity.plot([plot_sensitivity.read_study(out)], png, plot_sensitivity.study_bands(None, 1))
    except ValueError as e:  # no row finished yet: the table stands without its plot
        print(f"bridge_sensitivity: no plot ({e})")
        return
    except ImportError as e:  # matplotlib missing: likewise
        print(f"bridge_sensitivity: no plot ({e}); scripts/install_deps.sh installs matplotlib")
        return
    print(f"bridge_sensitivity: wrote {png}")


if __name__ == "__main__":
    main()
