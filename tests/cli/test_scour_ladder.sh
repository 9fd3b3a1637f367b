#!/usr/bin/env bash
# scripts/scour_ladder.py against values whose order is known: three levels f(dx) = f0 + C dx^2
# give p = 2 and the Richardson value f0 to round-off, with the GCI band Fs |f1 - f2| / 3; an
# oscillating ladder gets the half-range band; a run still going (scour_history.csv and run.json,
# no summary.json) counts with the 1 s means of its samples in [t - 1 s, t], as bridge_scour's.
set -euo pipefail
src=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
/usr/bin/python3 - "$work" <<'PY'
import json, os, sys
work = sys.argv[1]
times = ["1.8", "5", "10", "15", "20"]
def level(name, dx, f):
    d = os.path.join(work, name); os.makedirs(d)
    s = {"dx_m": dx, "particles": 100, "wall_time_per_simulated_second_s": 1.0}
    for key in ("mean_scour_under_deck_m_before_time_s", "time_averaged_scour_under_deck_m_at_time_s",
                "mean_scour_depth_m_before_time_s"):
        s[key] = {t: f(dx, float(t)) for t in times}
    json.dump(s, open(os.path.join(d, "summary.json"), "w"))
# monotone, second order: 3 cm + 5 m^-1 dx^2 (0.032, 0.008, 0.002 m of extra scour at 8 / 4 / 2 cm)
for name, dx in (("c", 0.08), ("m", 0.04), ("f", 0.02)):
    level(name, dx, lambda dx, t: 0.03 + 5.0 * dx * dx)
# oscillating: 10 / 8 / 11 cm
for name, dx, v in (("oc", 0.08, 0.10), ("om", 0.04, 0.08), ("of", 0.02, 0.11)):
    level(name, dx, lambda dx, t, v=v: v)
# a finest run still going, at t = 5 s: 0.05 s samples, scour 0.04 m before 4 s, 0.06 m from 4 s
d = os.path.join(work, "partial"); os.makedirs(d)
with open(os.path.join(d, "scour_history.csv"), "w") as f:
    f.write("time_s,max_scour_m,max_scour_under_deck_m\n")
    for k in range(101):
        t = 0.05 * k
        v = 0.06 if t >= 4.0 - 1e-9 else 0.04
        f.write(f"{t:.2f},{v + 0.01},{v}\n")
json.dump({"particles": 400, "config": {"discretisation": {"dx": 0.01}}},
          open(os.path.join(d, "run.json"), "w"))
PY
py=/usr/bin/python3
$py "$src/scripts/scour_ladder.py" "$work/c" "$work/m" "$work/f" --out "$work/mono" > /dev/null
$py "$src/scripts/scour_ladder.py" "$work/oc" "$work/om" "$work/of" --out "$work/osc" > /dev/null
$py "$src/scripts/scour_ladder.py" "$work/m" "$work/f" "$work/partial" --out "$work/part" > /dev/null
if $py "$src/scripts/scour_ladder.py" "$work/c" "$work/f" "$work/partial" > "$work/err.txt" 2>&1; then
  echo "FAIL: a ladder whose spacing does not halve was accepted"; exit 1
fi
grep -q "spacings must halve" "$work/err.txt" || { echo "FAIL: no halving error"; cat "$work/err.txt"; exit 1; }
$py - "$work" <<'PY'
import csv, sys
work = sys.argv[1]
# the CSV writes cm to 2 decimals: values that are exact at 2 decimals compare to 1e-6, the
# oscillating band 1.875 cm to the rounding (0.005 cm)
def rows(name):
    return list(csv.DictReader(open(f"{work}/{name}/scour_ladder.csv")))
bad = []
for r in rows("mono"):
    if abs(float(r["order_p"]) - 2.0) > 1e-6 or abs(float(r["richardson_cm"]) - 3.0) > 1e-6:
        bad.append(f"monotone: {r}")
    # band = 1.25 |f1 - f2| / (2^2 - 1) = 1.25 x 0.6 cm / 3 = 0.25 cm
    if abs(float(r["gci_band_cm"]) - 0.25) > 1e-6:
        bad.append(f"monotone band: {r}")
for r in rows("osc"):
    if r["order_p"] or r["richardson_cm"] or abs(float(r["gci_band_cm"]) - 1.25 * 1.5) > 0.005 + 1e-9:
        bad.append(f"oscillatory: {r}")
part = rows("part")
under = {r["time_s"]: r for r in part if r["measure"] == "1 s mean under the deck"}
# at 5 s: the samples in [4, 5] are 21, all 0.06 m; at 1.8 s all 0.04 m; 10 s not reached
if abs(float(under["5"]["dx_1cm"]) - 6.0) > 1e-9 or abs(float(under["1.8"]["dx_1cm"]) - 4.0) > 1e-9:
    bad.append(f"partial run's 1 s means: {under['5']} {under['1.8']}")
if under["10"]["dx_1cm"] != "" or under["10"]["gci_band_cm"] != "":
    bad.append(f"a time the partial run has not reached got a value: {under['10']}")
window = {r["time_s"]: r for r in part if r["measure"] == "1 s mean in the window"}
if abs(float(window["5"]["dx_1cm"]) - 7.0) > 1e-9:
    bad.append(f"partial run's window mean: {window['5']}")
md = open(f"{work}/part/scour_ladder.md").read()
if "still running, at t = 5 s" not in md:
    bad.append("the table does not say the finest run is still going")
if bad:
    print("FAIL:\n" + "\n".join(bad)); sys.exit(1)
print("ok: p = 2 and the Richardson value recovered, oscillation banded, a running level counted")
PY
