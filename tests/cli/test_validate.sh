#!/usr/bin/env bash
# validate: usage and scene errors, and short runs of each case that must write the documented
# files with consistent content.
#   test_validate.sh VALIDATE SOURCE_DIR WORK_DIR MODE
# MODE: errors | granular_collapse | zech_dambreak | flume_case2 | pipeline_scour | rough_channel
set -u
validate=$1; src=$2; work=$3; mode=$4
rm -rf "$work"; mkdir -p "$work"
fail=0
py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3

# expect CODE CMD...: CMD must exit with CODE (output in $work/last.out, last.err).
source "$(dirname "${BASH_SOURCE[0]}")/expect.sh"

# Checks a case folder with python: summary.json parses, every number in it and in the CSVs is
# finite where it must be, and the case-specific assertions in $2 hold.
check_py() {
  "$py" - "$1" <<PY || fail=1
import csv, json, math, os, sys
d = sys.argv[1]
def rows(path):
    with open(path, newline="") as f:
        r = list(csv.reader(f))
    return r[0], [[float(c) for c in row] for row in r[1:]]
def finite(v, what):
    assert isinstance(v, (int, float)) and math.isfinite(v), (what, v)
s = json.load(open(os.path.join(d, "summary.json")))
assert s["case"] == "$mode", s["case"]
$2
print("ok: $mode content")
PY
}

case $mode in
errors)
  # An unknown case exits 1 and lists the cases.
  if expect 1 "$validate" no_such_case --output "$work/unknown"; then
    for c in granular_collapse zech_dambreak flume_case2 pipeline_scour; do
      grep -q "$c" "$work/last.err" || { echo "FAIL: unknown case does not list $c"; fail=1; }
    done
    grep -q "no_such_case" "$work/last.err" || { echo "FAIL: unknown case not named"; fail=1; }
  fi
  [ -e "$work/unknown" ] && { echo "FAIL: unknown case created its output folder"; fail=1; }
  # A bad --set exits 2 with one line naming the key, and writes nothing.
  for c in granular_collapse zech_dambreak flume_case2 pipeline_scour; do
    if expect 2 "$validate" $c --output "$work/bad_$c" --set numerics.deltaa=0.1; then
      [ "$(wc -l < "$work/last.err")" -eq 1 ] || { echo "FAIL: $c: not one line"; cat "$work/last.err"; fail=1; }
      grep -q "numerics.deltaa" "$work/last.err" || { echo "FAIL: $c: key not named"; fail=1; }
    fi
    [ -e "$work/bad_$c" ] && { echo "FAIL: $c: a bad --set wrote $work/bad_$c"; fail=1; }
  done
  expect 2 "$validate" granular_collapse --output "$work/bad_dx" --dx 2.0 &&
    grep -q "discretisation.dx" "$work/last.err" || { echo "FAIL: --dx 2 not refused as a scene error"; fail=1; }
  # Usage errors exit 1; a non-empty output folder exits 3 and is left alone.
  expect 1 "$validate" granular_collapse || true
  expect 1 "$validate" zech_dambreak --output "$work/conv" --convergence || true
  expect 1 "$validate" flume_case2 --output "$work/conv" --convergence --dx 0.01 || true
  mkdir -p "$work/full"; echo keep > "$work/full/file"
  expect 3 "$validate" granular_collapse --output "$work/full" -q &&
    grep -q "not empty" "$work/last.err" || { echo "FAIL: non-empty folder not refused"; fail=1; }
  [ "$(cat "$work/full/file")" = keep ] || { echo "FAIL: touched a non-empty folder"; fail=1; }
  ;;
granular_collapse)
  out=$work/out
  expect 0 "$validate" granular_collapse --output "$out" --dx 0.02 --end-time 0.05 -q --threads 1 || exit 1
  grep -q "runout \[-\]" "$work/last.out" || { echo "FAIL: no table on stdout"; cat "$work/last.out"; fail=1; }
  for a in 0.5 1 2; do
    ls "$out/a_$a"/snapshot_*.h5 > /dev/null 2>&1 || { echo "FAIL: no snapshots in a_$a"; fail=1; }
    for f in run.json timeseries.csv snapshots.xdmf; do
      [ -f "$out/a_$a/$f" ] || { echo "FAIL: no a_$a/$f"; fail=1; }
    done
    grep -q '"completed": true' "$out/a_$a/run.json" || { echo "FAIL: a_$a not completed"; fail=1; }
  done
  check_py "$out" '
h, r = rows(os.path.join(d, "runout.csv"))
assert h == ["a", "runout", "law_1.2a", "law_1.9a23", "inside_envelope", "H_inf/L0"], h
assert [x[0] for x in r] == [0.5, 1, 2], r
for x in r:
    for v in x: finite(v, "runout.csv")
    assert x[4] in (0, 1)
    assert abs(x[2] - 1.2 * x[0]) < 1e-9 and abs(x[3] - 1.9 * x[0] ** (2 / 3)) < 1e-9
    assert 0 <= x[1] < 1, x          # 0.05 s: the columns have barely moved
    assert x[5] <= x[0] + 0.2 + 1e-9, x
h, p = rows(os.path.join(d, "profiles.csv"))
assert h == ["x_m", "height_a0.5_m", "height_a1_m", "height_a2_m"], h
assert len(p) > 10 and all(math.isfinite(x[0]) for x in p)
assert any(math.isfinite(x[3]) for x in p)
assert len(s["results"]) == 3
for res in s["results"]:
    assert res["sediment_mass_conserved"] is True, res
    assert res["sediment_mass_initial_kg_per_m"] == res["sediment_mass_final_kg_per_m"]
    assert res["sediment_particles_initial"] == res["sediment_particles_final"] > 0
    for k in ("runout", "H_inf_over_L0", "rms_speed_at_end_m_per_s", "wall_time_s", "end_time_s"):
        finite(res[k], k)
    assert abs(res["end_time_s"] - 0.05) < 1e-12
    assert res["config"]["discretisation"]["dx"] == 0.02
    assert res["config"]["phases"]["sand"]["viscosity_cap"] == 2000
'
  ;;
zech_dambreak|flume_case2)
  out=$work/out
  if [ $mode = zech_dambreak ]; then
    args=(--dx 0.02); run=$out/run; csvdir=$out; key=run
  else
    args=(--dx 0.01); run=$out/dx_0.01; csvdir=$run; key=runs
  fi
  expect 0 "$validate" $mode --output "$out" "${args[@]}" --end-time 0.05 -q --threads 1 "${@:5}" || exit 1
  grep -q "front x_f \[m\]" "$work/last.out" || { echo "FAIL: no table on stdout"; cat "$work/last.out"; fail=1; }
  ls "$run"/snapshot_*.h5 > /dev/null 2>&1 || { echo "FAIL: no snapshots in $run"; fail=1; }
  grep -q '"completed": true' "$run/run.json" || { echo "FAIL: $run not completed"; fail=1; }
  check_py "$out" '
run = s["'$key'"]
run = run[0] if isinstance(run, list) else run
h, p = rows(os.path.join("'$csvdir'", "profiles.csv"))
assert h == ["x_m", "surface_t0.05s_m", "bed_t0.05s_m"], h
bed_top = run["bed_top_m"]
for x in p:
    finite(x[0], "x")
    if x[0] < run["profile_x_end_m"] - 0.3 and x[0] > 0.1:   # the bed covers the flume floor
        finite(x[2], "bed"); finite(x[1], "surface")
        assert abs(x[2] - bed_top) < 0.03, x   # 0.05 s: the bed has barely moved
        assert x[1] >= x[2] - 1e-12
h, f = rows(os.path.join("'$csvdir'", "front.csv"))
assert h == ["time_s", "front_x_m", "ritter_x_m"], h
assert len(f) == 6 and abs(f[-1][0] - 0.05) < 1e-9, f
for x in f:
    for v in x: finite(v, "front.csv")
    # behind Ritter (the front is the edge of a bin, so within one bin of it)
    assert run["x_gate_m"] <= x[1] <= x[2] + run["profile_bin_m"] + 1e-9, x
for m in run["mass"]:
    assert m["mass_conserved"] is True, m
    assert m["mass_initial_kg_per_m"] == m["mass_final_kg_per_m"] and m["particles_final"] > 0
assert run["config"]["time"]["end"] == 0.05
for q in run["profiles"]:
    for k in ("front_x_m", "ritter_x_m", "surface_at_gate_m", "bed_at_gate_m", "lowest_bed_m"):
        finite(q[k], k)
if "'$mode'" == "flume_case2":
    h, t = rows(os.path.join("'$csvdir'", "trap.csv"))
    assert h == ["time_s", "sand_particles", "trap_mass_kg_per_m", "water_particles"], h
    assert len(t) == 6 and all(x[1] == 0 and x[2] == 0 for x in t), t   # nothing there yet
    h, c = rows(os.path.join(d, "convergence.csv"))
    assert h[:2] == ["dp_m", "trap_mass_kg_per_m"] and len(c) == 1 and c[0][0] == 0.01, (h, c)
    assert run["trap_mass_kg_per_m"] == 0 and math.isnan(c[0][3])     # no arrival at 0.05 s
'
  ;;
pipeline_scour)
  # dx = 2 cm (D / 2.5), 0.5 s: the current is set up, the bed has barely moved.
  out=$work/out
  expect 0 "$validate" pipeline_scour --output "$out" --dx 0.02 --end-time 0.5 -q --threads 1 || exit 1
  grep -q "S/D Mao curve" "$work/last.out" || { echo "FAIL: no table on stdout"; cat "$work/last.out"; fail=1; }
  grep -q '"completed": true' "$out/run/run.json" || { echo "FAIL: run not completed"; fail=1; }
  for f in scour_depth.png bed_profiles.png; do
    [ -s "$out/$f" ] || { echo "FAIL: no $f"; fail=1; }
  done
  check_py "$out" '
h, r = rows(os.path.join(d, "scour_history.csv"))
assert h == ["time_s", "scour_depth_m", "scour_over_D", "scour_x_m", "section_depth_m",
             "section_velocity_m_per_s", "sand_particles"], h
assert len(r) == 6 and abs(r[-1][0] - 0.5) < 1e-9, r
for x in r:
    for v in x: finite(v, "scour_history.csv")
    assert x[2] >= 0 and abs(x[2] - x[1] / 0.05) < 1e-9, x
    assert x[2] < 0.2, x                        # 0.5 s: less than a particle of scour
h, p = rows(os.path.join(d, "bed_profiles.csv"))
assert h == ["x_m", "bed_t0.5s_m"], h
assert len(p) > 10 and all(math.isfinite(x[0]) and math.isfinite(x[1]) for x in p), p
# Mass: inside + out + removed - in = initial, to round-off; the sand stays or is counted.
for m in s["mass"]:
    assert abs(m["balance_relative_error"]) < 1e-12, m
    if m["phase"] == "sand":
        assert m["in_kg_per_m"] == 0, m
        lost = m["initial_kg_per_m"] - m["final_kg_per_m"]
        assert abs(lost - m["out_kg_per_m"] - m["removed_kg_per_m"]) <= 1e-12 * m["initial_kg_per_m"], m
assert s["sand_particles_initial"] >= s["sand_particles_final"] > 0
# The current 2 D inside the inflow: the set velocity within 5%, the set depth within 5%.
assert abs(s["section_velocity_second_half_mean_m_per_s"] - 0.35) < 0.05 * 0.35, s
assert abs(s["section_depth_second_half_mean_m"] - 0.35) < 0.05 * 0.35, s
assert len(s["at_times"]) == 1 and s["at_times"][0]["time_s"] == 0.5
sd = s["at_times"][0]["s_over_d"]
finite(sd, "S/D"); assert sd >= 0
finite(s["wall_s_per_simulated_s"], "cost"); assert s["particles"] > 1000
assert s["config"]["discretisation"]["dx"] == 0.02
assert s["config"]["walls"][3]["shape"] == "circle"
'
  ;;
rough_channel)
  # H / dx = 4, 2 s of each closure and of the sand bed: the documented files and fields.
  out=$work/out
  expect 0 "$validate" rough_channel --output "$out" --dx 0.025 --end-time 2 -q --threads 1 || exit 1
  grep -q "vs Keulegan" "$work/last.out" || { echo "FAIL: no table on stdout"; cat "$work/last.out"; fail=1; }
  check_py "$out" '
assert abs(s["keulegan_velocity_m_per_s"] - 0.0990454 * 16.0190775) < 1e-4, s
assert abs(s["bed_shear_momentum_balance_Pa"] - 9.81) < 1e-9, s
r = s["results"]
assert [x["turbulence"] for x in r] == ["mixing_length", "sps", "none", "mixing_length"], r
assert [x["bed"] for x in r] == ["rough_wall"] * 3 + ["sand"], r
for x in r:
    assert x["depth_over_dx"] == 4 and x["averaged_samples"] == 2, x
    for k in ["depth_mean_velocity_m_per_s", "keulegan_velocity_m_per_s", "bed_shear_Pa",
              "profile_max_error_0.1H_0.6H", "wall_time_s"]:
        finite(x[k], k)
    # From rest under g S = 0.0981 m/s^2: after 2 s below g S t, and moving.
    assert 0.05 < x["depth_mean_velocity_m_per_s"] < 0.0981 * 2, x
    assert x["bed_shear_Pa"] > 0 and not x["ran_away"], x
    assert x["config"]["numerics"]["turbulence"] == x["turbulence"], x
h, p = rows(os.path.join(d, "profiles.csv"))
assert h == ["run", "dx_m", "z_m", "u_m_per_s", "log_law_m_per_s"], h
assert len(p) == 16, len(p)
h, t = rows(os.path.join(d, "history.csv"))
assert h == ["run", "dx_m", "t_s", "U_m_per_s"], h
assert len(t) == 20, len(t)
'
  ;;
esac
[ $fail -eq 0 ] && echo "ok validate $mode"
exit $fail
