#!/usr/bin/env bash
# bridge_scour's default scene, coarse (dx = 8 cm) and short (0.6 s, the deck 1 m from the
# reservoir so that the wave reaches it): every documented output is written, mass is exact, no
# particle is lost, the wave has loaded the deck; the section it records at x = -2 m feeds a near
# field from there, whose depth and velocity upstream of the deck follow the full run's and whose
# mass balances; bad input exits 2 and writes nothing.
set -eu
app=$1; work=$2
rm -rf "$work"
"$app" --output "$work/run" --end-time 0.6 --set discretisation.dx=0.08 \
  --set bridge.gate_to_deck=1.0 --record-section -2 -q > "$work.log"
cat "$work.log"
for f in run.json timeseries.csv snapshots.xdmf summary.json scour_history.csv section.csv profiles.csv probes.csv \
         bed_shear.csv deck_field_t0.6.csv scour_profiles.png scour_history.png bed_shear.png \
         deck_force.png deck_field_t0.6.png; do
  test -s "$work/run/$f" || { echo "missing $f"; exit 1; }
done
ls "$work"/run/snapshot_*.h5 > /dev/null
grep -q "scour depth \[cm\] under the deck" "$work.log"  # the terminal table
/usr/bin/python3 - "$work/run" <<'PY'
import csv, json, math, sys
run = sys.argv[1]
s = json.load(open(run + "/summary.json"))
assert s["mass_conserved_exactly"] is True, s
assert s["particles_lost"] == 0, s
assert s["end_time_s"] == 0.6, s
assert s["dx_m"] == 0.08 and s["particles"] > 1000, s
assert math.isfinite(s["max_scour_depth_final_m"]), s
assert abs(s["initial_bed_level_m"]) < 0.08, s  # the bed top lies within a spacing of y = 0
assert s["deck_drag_peak_N_per_m"] > 100, s  # the wave has hit the deck
rows = list(csv.DictReader(open(run + "/scour_history.csv")))
assert len(rows) == 13, len(rows)  # t = 0, 0.05, ..., 0.6 s
# The 1 s mean before the end: here every sample (the run is shorter than the window); no paper
# reporting time (1.8 s, ...) is reached, so the per-time means are empty.
assert s["mean_scour_window_s"] == 1.0, s
mean = sum(float(r["max_scour_m"]) for r in rows) / len(rows)
assert abs(s["mean_scour_depth_final_m"] - mean) < 1e-9, (s["mean_scour_depth_final_m"], mean)
assert s["mean_scour_depth_m_before_time_s"] == {}, s
assert float(rows[-1]["time_s"]) == 0.6
masses = {(r["mass_water_kg_per_m"], r["mass_sand_kg_per_m"]) for r in rows}
assert len(masses) == 1, masses  # exact, sample by sample
front = [float(r["front_x_m"]) for r in rows]
assert front[0] == -1.0 and front[-1] > front[0], front  # the surge has left the reservoir
prof = list(csv.DictReader(open(run + "/profiles.csv")))
# the bed at each time, then its mean over the 1 s before (here the whole run)
assert list(prof[0]) == ["x_m", "y_bed_t0s_m", "y_bed_t0.6s_m", "y_bed_mean_to_t0.6s_m"], list(prof[0])
shear = list(csv.DictReader(open(run + "/bed_shear.csv")))
assert list(shear[0]) == ["x_m", "tau_bed_mean_to_t0.6s_Pa"], list(shear[0])
# The deck's pressure probes: 31 points along the underside (every 10 cm of L = 3 m), 7 up the
# front face (0.3 m), every 0.05 s; the surge has loaded the front by 0.6 s.
probes = list(csv.DictReader(open(run + "/probes.csv")))
under = [r for r in probes if r["probe"] == "deck_underside"]
front = [r for r in probes if r["probe"] == "deck_front"]
assert len(under) == 13 * 31 and len(front) == 13 * 7, (len(under), len(front))
assert {float(r["y_m"]) for r in under} == {0.5} and {float(r["x_m"]) for r in front} == {0.0}
late = [float(r["p_Pa"]) for r in front if float(r["time_s"]) > 0.3 and r["p_Pa"]]
assert late and max(late) > 1000, late  # > 1 kPa on the face the surge hits
PY
# The near field from x = -2 m (1 m into the reservoir), fed by the recorded section.
"$app" --config "$(dirname "$0")/../../configs/bridge_scour_nearfield.toml" --output "$work/near" \
  --end-time 0.6 --set discretisation.dx=0.08 --set bridge.gate_to_deck=1.0 \
  --set bridge.near_field=2.0 --set "bridge.inflow=\"$work/run/section.csv\"" -q > "$work.near.log"
cat "$work.near.log"
/usr/bin/python3 - "$work/run" "$work/near" <<'PY'
import csv, json, math, sys
full, near = sys.argv[1], sys.argv[2]
sec = list(csv.DictReader(open(full + "/section.csv")))
assert list(sec[0]) == ["time_s", "depth_m", "velocity_m_per_s"] and len(sec) == 13, sec[0]
assert abs(float(sec[0]["depth_m"]) - 1.5) < 0.08, sec[0]  # the reservoir, to a spacing
s = json.load(open(near + "/summary.json"))
assert s["near_field_m"] == 2.0 and s["inflow"].endswith("section.csv"), s
assert s["mass_conserved_exactly"] is True and s["mass_balance_relative_error"] < 1e-12, s
assert s["particles_lost"] == 0 and s["particles_entered"] > 0, s
f = {r["time_s"]: r for r in csv.DictReader(open(full + "/scour_history.csv"))}
n = {r["time_s"]: r for r in csv.DictReader(open(near + "/scour_history.csv"))}
# dx = 8 cm, 0.5 m from the inflow: the depth to half a spacing, the velocity to 5% of the
# surge's 2 m/s (measured: 0.012 m and 0.071 m/s rms)
for key, tol in (("depth_upstream_m", 0.04), ("velocity_upstream_m_per_s", 0.1)):
    d = [float(n[t][key]) - float(f[t][key]) for t in f]
    rms = math.sqrt(sum(x * x for x in d) / len(d))
    assert rms < tol, (key, rms)
    print(f"near field vs full at x = -L/2: rms {key} difference {rms:.3g}")
PY
# Bad input: one-line error naming the key, exit code 2, nothing written.
set +e
"$app" --output "$work/bad" --set bridge.opening_height=-1 -q 2> "$work/err.txt"
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "expected exit 2, got $rc"; exit 1; }
grep -q "bridge.opening_height" "$work/err.txt"
[ ! -e "$work/bad" ] || { echo "wrote $work/bad"; exit 1; }
echo "bridge_scour CLI: ok"
