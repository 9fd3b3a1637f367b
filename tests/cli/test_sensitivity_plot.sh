#!/usr/bin/env bash
# scripts/bridge_sensitivity.py --table-only and scripts/plot_sensitivity.py on study folders of
# known values: a row's 1 s means and time-averaged bed plotted in cm as summary.json gives them in
# m; a row run as an ensemble (ROW_m1 ... ROW_m3) as the members' mean and sample standard
# deviation, the same as the table's ensemble line; a row still running (checkpoints, no
# summary.json) left out; the band's half-widths read and checked, once for every study or once
# per study; bad input exits non-zero naming the folder or flag and writes no plot.
set -euo pipefail
src=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
py=/usr/bin/python3
$py - "$work" <<'PY'
import json, os, sys
work = sys.argv[1]
times = ["1.8", "5", "10"]
def row(study, name, mean, bed, dx=0.04):
    d = os.path.join(work, study, name); os.makedirs(d)
    s = {"dx_m": dx, "git_hash": "0123456789ab", "particles": 100, "steps": 10, "wall_time_s": 60.0,
         "wall_time_total_s": 120.0, "wall_time_per_simulated_second_s": 12.0,
         "mean_scour_under_deck_m_before_time_s": dict(zip(times, mean)),
         "time_averaged_scour_under_deck_m_at_time_s": dict(zip(times, bed)),
         "mean_scour_depth_m_before_time_s": dict(zip(times, mean)),
         "time_averaged_scour_depth_m_at_time_s": dict(zip(times, bed))}
    json.dump(s, open(os.path.join(d, "summary.json"), "w"))
row("a", "default", [0.01, 0.10, 0.09], [0.005, 0.09, 0.08])
row("a", "cap_1e4", [0.012, 0.07, 0.06], [0.006, 0.06, 0.05])
for m, v in ((1, 0.03), (2, 0.04), (3, 0.05)):  # deck_0.1 members: 3 / 4 / 5 cm at 5 s
    row("a", f"deck_0.1_m{m}", [0.005, v, v], [0.0, v - 0.005, v - 0.005])
os.makedirs(os.path.join(work, "a", "floor_0", "checkpoints"))  # still running: no summary.json
row("b", "default", [0.02, 0.11, 0.09], [0.01, 0.10, 0.08], dx=0.02)
os.makedirs(os.path.join(work, "empty"))
open(os.path.join(work, "in.csv"), "w").close()
PY
# the table and the study's plot
$py "$src/scripts/bridge_sensitivity.py" --inflow "$work/in.csv" --out "$work/a" --table-only \
  --rows deck_0.1 --members 3 > "$work/table.txt"
test -s "$work/a/sensitivity.png" || { echo "FAIL: bridge_sensitivity wrote no sensitivity.png"; exit 1; }
# two studies side by side, one band for both and one band each
$py "$src/scripts/plot_sensitivity.py" "$work/a:dx = 4 cm" "$work/b" --out "$work/two.png" > /dev/null
$py "$src/scripts/plot_sensitivity.py" "$work/a" "$work/b" --band 0.25,2.8,2.8 --band 2.6,2.8,2.8 \
  --out "$work/two_bands.png" > /dev/null
expect_fail() {  # expect_fail MESSAGE ARGS...: exit non-zero, MESSAGE on stderr, no plot
  local msg=$1; shift
  rm -f "$work/bad.png"
  if $py "$src/scripts/plot_sensitivity.py" "$@" --out "$work/bad.png" > "$work/err.txt" 2>&1; then
    echo "FAIL: plot_sensitivity accepted $*"; exit 1
  fi
  grep -q "$msg" "$work/err.txt" || { echo "FAIL: '$*' did not say '$msg':"; cat "$work/err.txt"; exit 1; }
  test ! -e "$work/bad.png" || { echo "FAIL: '$*' wrote a plot"; exit 1; }
}
expect_fail "empty: no row has a summary.json yet" "$work/empty"
expect_fail "nowhere: no such study folder" "$work/nowhere"
expect_fail "band 1,2: give 3 half-widths" "$work/a" --band 1,2
expect_fail "band 1,-2,3: give 3 half-widths" "$work/a" --band 1,-2,3
expect_fail "band given 2 times for 1 study:" "$work/a" --band 1,2,3 --band 1,2,3
expect_fail "band given 2 times for 3 studies" "$work/a" "$work/b" "$work/a" --band 1,2,3 --band 1,2,3
$py - "$src" "$work" <<'PY'
import os, statistics, sys
src, work = sys.argv[1:3]
sys.path.insert(0, os.path.join(src, "scripts"))
import plot_sensitivity as ps
from bridge_sensitivity import mean_std
bad = []
label, rows = ps.read_study(os.path.join(work, "a"))
if label != "dx = 4 cm (0123456)":
    bad.append(f"default label {label!r}")
if sorted(rows) != ["cap_1e4", "deck_0.1", "default"]:
    bad.append(f"rows read {sorted(rows)} (floor_0 is still running: no summary.json)")
cap = rows["cap_1e4"]
want = {"1.8": 1.2, "5": 7.0, "10": 6.0}
for t, v in want.items():
    got = cap["mean_scour_under_deck_m_before_time_s"][t]
    if len(got) != 1 or abs(got[0] - v) > 1e-9:
        bad.append(f"cap_1e4 1 s mean at {t} s: {got} cm, want [{v}]")
ens = rows["deck_0.1"]["mean_scour_under_deck_m_before_time_s"]["5"]
m, sd = mean_std(ens)
if abs(m - 4.0) > 1e-9 or abs(sd - 1.0) > 1e-9:  # 3, 4, 5 cm: mean 4, sample sd 1
    bad.append(f"deck_0.1 ensemble at 5 s: {ens} -> {m} +- {sd}, want 4 +- 1")
table = open(os.path.join(work, "a", "sensitivity.md")).read()
if "4.00 +- 1.00" not in table or "mean +- std of 3 members" not in table:
    bad.append("the table's ensemble line is not the plot's 4.00 +- 1.00 cm at 5 s:\n" + table)
if ps.band_cm("0.25,2.8,2.8") != [0.25, 2.8, 2.8]:
    bad.append("band not read")
if ps.study_bands(None, 2) != [[0.25, 2.8, 2.8]] * 2:
    bad.append(f"default bands {ps.study_bands(None, 2)}")
if ps.study_bands(["1,2,3"], 2) != [[1, 2, 3]] * 2:
    bad.append("one --band is not every study's")
if ps.study_bands(["1,2,3", "4,5,6"], 2) != [[1, 2, 3], [4, 5, 6]]:
    bad.append("two --band values are not the two studies' in order")
# the drawn bands: study a's default 1 / 10 / 9 cm with 0.25 / 2.8 / 2.8, study b's 2 / 11 / 9 cm
# with 2.6 / 0 / 1 (a zero half-width draws nothing)
spans = ps.default_spans([ps.read_study(os.path.join(work, d)) for d in ("a", "b")],
                         ps.study_bands(["0.25,2.8,2.8", "2.6,0,1"], 2))
want = [(0, "1.8", 0.75, 1.25), (0, "5", 7.2, 12.8), (0, "10", 6.2, 11.8),
        (1, "1.8", -0.6, 4.6), (1, "10", 8.0, 10.0)]
if len(spans) != len(want) or any(g[:2] != w[:2] or abs(g[2] - w[2]) > 1e-9 or abs(g[3] - w[3]) > 1e-9
                                  for g, w in zip(spans, want)):
    bad.append(f"default bands drawn {spans}, want {want}")
for png in ("a/sensitivity.png", "two.png", "two_bands.png"):
    if os.path.getsize(os.path.join(work, png)) < 5000:
        bad.append(f"{png} is too small to hold the plot")
if bad:
    print("FAIL:\n" + "\n".join(bad)); sys.exit(1)
print("ok: rows in cm, the ensemble's mean +- sd as the table's, a running row left out, bad input refused")
PY
