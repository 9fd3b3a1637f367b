#!/usr/bin/env bash
# Restart is bit for bit: a run of M steps and a run of N steps resumed to M steps give the same
# final checkpoint (byte for byte), the same timeseries.csv, the same snapshots and XDMF index,
# for a water dam break (also with [neighbors] re-sorting every 7 steps on 5x5 cells), a saturated
# sand bed (also with the implicit viscous solve) and Zech's dam break with evolving h and a gate
# removed after the restart; the water dam break, Zech's and the implicit bed with the leapfrog;
# the water dam break and Zech's with a Verlet list.
# Both stop with exit code 5 (--max-steps).
source "$(dirname "$0")/sph_run_test.sh"

case_() {  # name, N, M, scene, --set ...
  local name=$1 n=$2 m=$3 scene=$4
  shift 4
  local sets=(--set time.timeseries_interval=0 "$@")
  local a="$work/${name}_straight" b="$work/${name}_resumed"
  "$run" "$src/configs/$scene" "${sets[@]}" -o "$a" --max-steps "$m" -q > "$work/$name.a.log" 2>&1
  local rc=$?
  [ "$rc" -eq 5 ] || { echo "FAIL $name: straight run exit code $rc, expected 5"; cat "$work/$name.a.log"; fail=1; }
  "$run" "$src/configs/$scene" "${sets[@]}" -o "$b" --max-steps "$n" -q > "$work/$name.b.log" 2>&1
  rc=$?
  [ "$rc" -eq 5 ] || { echo "FAIL $name: first part exit code $rc, expected 5"; cat "$work/$name.b.log"; fail=1; }
  "$run" "$src/configs/$scene" "${sets[@]}" --resume "$b" --max-steps "$m" -q >> "$work/$name.b.log" 2>&1
  rc=$?
  [ "$rc" -eq 5 ] || { echo "FAIL $name: resumed part exit code $rc, expected 5"; cat "$work/$name.b.log"; fail=1; }
  grep -q "resumed from .*checkpoint_$(printf %010d "$n").bin (step $n" "$work/$name.b.log" ||
    { echo "FAIL $name: did not resume from step $n"; cat "$work/$name.b.log"; fail=1; }
  local ck
  ck=checkpoints/checkpoint_$(printf %010d "$m").bin
  for f in "$ck" timeseries.csv snapshots.xdmf $(cd "$a" && ls snapshot_*.h5); do
    if ! cmp -s "$a/$f" "$b/$f"; then echo "FAIL $name: $f differs"; fail=1; fi
  done
  local rows
  rows=$(($(wc -l < "$b/timeseries.csv") - 1))
  [ "$rows" -eq $((m + 1)) ] || { echo "FAIL $name: $rows time-series rows, expected $((m + 1))"; fail=1; }
  grep -q '"completed": false' "$b/run.json" || { echo "FAIL $name: run.json not completed = false"; fail=1; }
  echo "ok $name: $n + $((m - n)) steps = $m steps, byte-identical ($(ls "$a" | wc -l) files)"
}

case_ water 60 120 dam_break.toml --set discretisation.dx=0.02 --set time.output_interval=0.005
case_ sediment 60 120 bed_at_rest.toml --set time.output_interval=0.005
# The implicit viscous solve: its warm start (a_visc) and totals are in the checkpoint.
case_ implicit 60 120 bed_at_rest.toml --set time.output_interval=0.005 \
  --set numerics.viscous_integration='"implicit"' --set phases.sand.viscosity_cap=1e5
# Re-sorting every 7 steps (the cell grid, no Verlet list), stopped between two sorts (61 = 7 x 8 + 5): the sort schedule follows
# the step count and the checkpoint keeps the storage order, so the resume is still exact.
case_ sort_interval 61 120 dam_break.toml --set discretisation.dx=0.02 \
  --set time.output_interval=0.005 --set neighbors.sort_interval=7 --set neighbors.cells_per_support=2 \
  --set neighbors.skin=0
# A Verlet list ([neighbors] skin): whether it is still valid, and the list itself, follow from
# its reference state in the checkpoint (x_list, list_slot), so the resumed run reuses the list
# the straight run has at step N (water), and rebuilds where it does (Zech's gate removal).
case_ verlet_list 150 200 dam_break.toml --set discretisation.dx=0.02 \
  --set time.output_interval=0.005 --set neighbors.skin=0.1
case_ verlet_gate 70 110 zech_dambreak.toml --set discretisation.dx=0.02 \
  --set time.start=-0.004 --set time.output_interval=0.004 --set neighbors.skin=0.2 \
  --set numerics.integrator='"leapfrog"'
case_ gate_evolving_h 10 60 zech_dambreak.toml --set discretisation.dx=0.02 \
  --set time.start=-0.004 --set discretisation.evolving_h=true --set time.output_interval=0.004
# The leapfrog carries its rates and half-kicked state from step to step: the checkpoint holds
# them, so the resumed run does not evaluate again (water, and Zech's dam break with its gate removed after the restart).
case_ leapfrog_water 60 120 dam_break.toml --set discretisation.dx=0.02 \
  --set time.output_interval=0.005 --set numerics.integrator='"leapfrog"'
case_ leapfrog_gate 10 60 zech_dambreak.toml --set discretisation.dx=0.02 \
  --set time.start=-0.004 --set discretisation.evolving_h=true --set time.output_interval=0.004 \
  --set numerics.integrator='"leapfrog"'
case_ leapfrog_implicit 60 120 bed_at_rest.toml --set time.output_interval=0.005 \
  --set numerics.integrator='"leapfrog"' --set numerics.viscous_integration='"implicit"' \
  --set phases.sand.viscosity_cap=1e5

# A stopped run resumed to its end completes: exit 0, run.json completed = true, a final
# checkpoint and a final snapshot at the end time.
w="$work/water_resumed"
"$run" "$src/configs/dam_break.toml" --set time.timeseries_interval=0 --set discretisation.dx=0.02 \
  --set time.output_interval=0.005 --end-time 0.03 --resume "$w" -q > "$work/complete.log" 2>&1
rc=$?
[ "$rc" -eq 0 ] && grep -q '"completed": true' "$w/run.json" && grep -q '"end_time_s": 0.03' "$w/run.json" ||
  { echo "FAIL resumed run to the end: exit $rc"; cat "$work/complete.log" "$w/run.json"; fail=1; }
last=$(ls "$w"/checkpoints/checkpoint_*.bin | tail -1)
[ "$(basename "$last")" != checkpoint_0000000120.bin ] || { echo "FAIL no final checkpoint"; fail=1; }
[ "$(ls "$w"/checkpoints/*.bin | wc -l)" -eq 2 ] || { echo "FAIL checkpoint.keep = 2 not honoured"; ls "$w/checkpoints"; fail=1; }
grep -q 'Time Value="0.03"' "$w/snapshots.xdmf" || { echo "FAIL no final snapshot in the index"; fail=1; }
echo "ok resumed to the end: completed, final checkpoint $(basename "$last"), $(grep -c '<Time ' "$w/snapshots.xdmf") snapshots indexed"

# A folder without checkpoints cannot be resumed (exit 3), and a checkpoint of another scene is
# refused (exit 4) without touching the folder.
"$run" "$src/configs/dam_break.toml" --resume "$work/nothing" -q > "$work/none.log" 2>&1
rc=$?
[ "$rc" -eq 3 ] && grep -q "no checkpoints/ folder" "$work/none.log" ||
  { echo "FAIL resume of a missing folder: exit $rc"; cat "$work/none.log"; fail=1; }
before=$(cd "$work/water_resumed" && md5sum timeseries.csv run.json)
"$run" "$src/configs/dam_break.toml" --set discretisation.dx=0.025 --resume "$work/water_resumed" -q > "$work/other.log" 2>&1
rc=$?
[ "$rc" -eq 4 ] && grep -q "is of another scene" "$work/other.log" ||
  { echo "FAIL resume with another scene: exit $rc"; cat "$work/other.log"; fail=1; }
[ "$before" = "$(cd "$work/water_resumed" && md5sum timeseries.csv run.json)" ] ||
  { echo "FAIL resume with another scene changed the folder"; fail=1; }

# --resume without DIR continues the --output folder (bridge_scour's form), to the same
# checkpoint as the straight run; a file (the scene after a bare --resume) or another folder than
# --output as DIR is a usage error (exit 1) naming what is wrong.
sets=(--set time.timeseries_interval=0 --set discretisation.dx=0.02 --set time.output_interval=0.005)
f="$work/flag_form"
"$run" "$src/configs/dam_break.toml" "${sets[@]}" -o "$f" --max-steps 60 -q > "$work/flag.log" 2>&1
"$run" "$src/configs/dam_break.toml" "${sets[@]}" -o "$f" --resume --max-steps 120 -q >> "$work/flag.log" 2>&1
rc=$?
[ "$rc" -eq 5 ] && grep -q "resumed from .*checkpoint_0000000060.bin" "$work/flag.log" &&
  cmp -s "$f/checkpoints/checkpoint_0000000120.bin" "$work/water_straight/checkpoints/checkpoint_0000000120.bin" ||
  { echo "FAIL -o DIR --resume: exit $rc, or not the straight run's checkpoint"; cat "$work/flag.log"; fail=1; }
rc=0; "$run" "${sets[@]}" -o "$f" --resume "$src/configs/dam_break.toml" > "$work/flag_file.log" 2>&1 || rc=$?
[ "$rc" -eq 1 ] && grep -q "is a file, not a run folder" "$work/flag_file.log" ||
  { echo "FAIL --resume SCENE: exit $rc"; cat "$work/flag_file.log"; fail=1; }
rc=0; "$run" "$src/configs/dam_break.toml" -o "$work/elsewhere" --resume "$f" > "$work/flag_two.log" 2>&1 || rc=$?
[ "$rc" -eq 1 ] && grep -q "is not the --output folder" "$work/flag_two.log" && [ ! -e "$work/elsewhere" ] ||
  { echo "FAIL --resume DIR -o OTHER: exit $rc"; cat "$work/flag_two.log"; fail=1; }
echo "ok -o DIR --resume = --resume DIR (the straight run's checkpoint); a file or a second folder refused"
exit $fail
