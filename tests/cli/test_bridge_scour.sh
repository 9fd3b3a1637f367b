#!/usr/bin/env bash
# bridge_scour's default scene, coarse (dx = 8 cm) and short (0.6 s, the deck 1 m from the
# reservoir so that the wave reaches it): every documented output is written, mass is exact, no
# particle is lost, the wave has loaded the deck; bad input exits 2 and writes nothing.
set -eu
app=$1; work=$2
rm -rf "$work"
"$app" --output "$work/run" --end-time 0.6 --set discretisation.dx=0.08 \
  --set bridge.gate_to_deck=1.0 -q > "$work.log"
cat "$work.log"
for f in run.json timeseries.csv snapshots.xdmf summary.json scour_history.csv profiles.csv \
         bed_shear.csv deck_field_t0.6.csv scour_profiles.png scour_history.png bed_shear.png \
         deck_force.png deck_field_t0.6.png; do
  test -s "$work/run/$f" || { echo "missing $f"; exit 1; }
done
ls "$work"/run/snapshot_*.h5 > /dev/null
grep -q "max scour" "$work.log"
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
assert list(prof[0]) == ["x_m", "y_bed_t0s_m", "y_bed_t0.6s_m"], list(prof[0])
shear = list(csv.DictReader(open(run + "/bed_shear.csv")))
assert list(shear[0]) == ["x_m", "tau_bed_mean_to_t0.6s_Pa"], list(shear[0])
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
