#!/usr/bin/env bash
# Numerical failures: a NaN injected into one particle, an exploding time step (one particle
# made fast, or the whole block), a wall particle
# pushed off its place, a density out of band, an implicit viscous solve that does not converge and
# a jet leaving the domain each stop the run with
# exit code 6 and one message naming the particle and the step; failed_state.h5 is written and
# h5py reads it. With [checks] outside = "remove" the jet's particles are removed instead,
# counted by side in timeseries.csv, and mass + removed mass is the initial mass at every row.
source "$(dirname "$0")/sph_run_test.sh"
scene=$src/configs/dam_break.toml
base=(--set discretisation.dx=0.02 --set time.end=0.05)

py=/usr/bin/python3  # Debian's, with python3-h5py (scripts/install_deps.sh)

check() {  # name, expected step, names a particle (1/0), text the message must contain, args...
  local name=$1 step=$2 particle=$3 expect=$4
  shift 4
  local out="$work/$name"
  "$@" -o "$out" -q > "$work/$name.stdout" 2> "$work/$name.log"
  local rc=$?
  [ "$rc" -eq 6 ] || { echo "FAIL $name: exit code $rc, expected 6"; cat "$work/$name.log"; fail=1; return; }
  grep -q "numerical failure at step $step, t = " "$work/$name.log" ||
    { echo "FAIL $name: message does not name step $step"; cat "$work/$name.log"; fail=1; }
  grep -qF -- "$expect" "$work/$name.log" ||
    { echo "FAIL $name: message lacks '$expect'"; cat "$work/$name.log"; fail=1; }
  [ "$particle" -eq 0 ] || grep -q "particle [0-9]* (row [0-9]* of failed_state.h5, id [0-9]*; .*, phase .*) at x = (" "$work/$name.log" ||
    { echo "FAIL $name: message does not name the particle"; cat "$work/$name.log"; fail=1; }
  [ "$(grep -c . "$work/$name.log")" -eq 1 ] || { echo "FAIL $name: more than one line"; cat "$work/$name.log"; fail=1; }
  if $py -c "import h5py" 2> /dev/null; then
    $py - "$out/failed_state.h5" "$step" <<'PY' || { echo "FAIL $name: failed_state.h5 not readable"; fail=1; }
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    assert not sys.argv[2].isdigit() or int(f.attrs["step"]) == int(sys.argv[2]), f.attrs["step"]
    assert f["x"].shape[1] == 2 and f["x"].shape[0] == f["rho"].shape[0] > 0
PY
  else
    [ -s "$out/failed_state.h5" ] || { echo "FAIL $name: no failed_state.h5"; fail=1; }
    echo "  (h5py missing: only the file's presence checked)"
  fi
  grep -q '"failure": "numerical failure' "$out/run.json" || { echo "FAIL $name: run.json has no failure"; fail=1; }
  grep -q '"completed": false' "$out/run.json" || { echo "FAIL $name: run.json completed"; fail=1; }
  echo "ok $name: $(cut -c1-160 "$work/$name.log")..."
}

# An implicit viscous solve held to 1 iteration at an unreachable tolerance: exit 6 at the first
# step, naming the residual and the particle where it is largest (not a hang).
check viscous_solve 1 1 "the implicit viscous solve did not converge: relative residual" \
  "$run" "$src/configs/bed_at_rest.toml" --set numerics.viscous_integration='"implicit"' \
  --set phases.sand.viscosity_cap=1e5 --set numerics.viscous_max_iterations=1 \
  --set numerics.viscous_tolerance=1e-12
check nan 5 1 "NaN or Inf in the state or rates of particle" \
  env SPH_TEST_INJECT=nan@5 "$run" "$scene" "${base[@]}"
check exploding_dt 5 1 "is below checks.dt_min = 1e-09 s; the limiting speed: particle" \
  env SPH_TEST_INJECT=speed@4 "$run" "$scene" "${base[@]}"
check fast_start 1 1 "(limited by cfl) is below checks.dt_min = 1e-09 s" \
  "$run" "$scene" "${base[@]}" --set "blocks[0].velocity=[1.0e8, 0.0]"
check wall_pushed 3 1 "more than checks.wall_tolerance = 0.01 dx from its prescribed path" \
  env SPH_TEST_INJECT=push_wall@3 "$run" "$scene" "${base[@]}"
check density_band 1 1 "outside [checks.density_min, checks.density_max] = [0.5, 1.001] rho0" \
  "$run" "$scene" "${base[@]}" --set checks.density_max=1.001
check jet_stops '[0-9]*' 1 "fluid particle(s) left the domain [0, 1] x [0, 0.5] m" \
  "$run" "$src/tests/cli/jet.toml" --set checks.outside='"stop"'

# The jet with removal: counts by side and exact mass balance at every row.
"$run" "$src/tests/cli/jet.toml" -o "$work/jet" -q > "$work/jet.log" 2>&1
rc=$?
[ "$rc" -eq 0 ] || { echo "FAIL jet: exit code $rc"; cat "$work/jet.log"; fail=1; }
grep -q "warning: .* fluid particles (.*% of .*) removed by t = .* s (through x_min" "$work/jet.log" || { echo "FAIL jet: no removal warning"; fail=1; }
$py - "$work/jet/timeseries.csv" <<'PY' || fail=1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
n0, m0 = int(rows[0]["fluid_particles"]), float(rows[0]["mass_water_kg_per_m"])
sides = ["removed_through_" + s for s in ("x_min", "x_max", "y_min", "y_max")]
for r in rows:
    removed = sum(int(r[s]) for s in sides)
    assert int(r["fluid_particles"]) + removed == n0, r
    m = float(r["mass_water_kg_per_m"]) + float(r["removed_mass_water_kg_per_m"])
    assert abs(m - m0) <= 1e-11 * m0, (m, m0)
last = rows[-1]
by_side = [int(last[s]) for s in sides]
assert by_side[1] > 0 and by_side[2] > 0 and by_side[0] == 0 and by_side[3] == 0, by_side
assert 0 < int(last["fluid_particles"]) < n0, last["fluid_particles"]
print(f"ok jet: {n0} fluid particles, removed through x_max {by_side[1]}, y_min {by_side[2]}; "
      f"{last['fluid_particles']} left; mass + removed mass = {m0} kg/m at all {len(rows)} rows")
PY
grep -q '"removed_particles": ' "$work/jet/run.json" || { echo "FAIL jet: run.json lacks removed_particles"; fail=1; }

# The removal limit: more than max_removed_fraction removed is a failure.
check removal_limit '[0-9]*' 0 "more than checks.max_removed_fraction = 0.05" \
  "$run" "$src/tests/cli/jet.toml" --set checks.max_removed_fraction=0.05
exit $fail
