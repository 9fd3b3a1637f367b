#!/usr/bin/env bash
# bridge_scour --resume: a coarse, short run stopped at --max-steps (exit 5) and resumed gives
# the same outputs, byte for byte, as the uninterrupted run: the time series, the scour history,
# the time-averaged bed shear, the profiles, the deck field, snapshots and XDMF index, and the
# same summary.json apart from wall time and command line (wall_time_total_s adds the first
# leg's wall time, recorded beside its checkpoint); a finished run extended with
# --resume --end-time equals the longer straight run, and an extension too short is refused.
set -u
app=$1
work=$2
rm -rf "$work"; mkdir -p "$work"
fail=0
args=(--end-time 0.2 --set discretisation.dx=0.08 --set bridge.gate_to_deck=1.0 -q)
"$app" "${args[@]}" -o "$work/straight" > "$work/straight.log" 2>&1 || { echo "FAIL straight run"; cat "$work/straight.log"; fail=1; }
"$app" "${args[@]}" -o "$work/resumed" --max-steps 150 > "$work/resumed.log" 2>&1
rc=$?
[ "$rc" -eq 5 ] || { echo "FAIL first part: exit code $rc, expected 5"; cat "$work/resumed.log"; fail=1; }
# The first leg's wall time, beside its stop checkpoint: the resumed run's total adds it.
wall150=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["wall_time_s"])' \
  "$work/resumed/checkpoints/checkpoint_0000000150.bin.json") || { echo "FAIL no wall-time record beside the stop checkpoint"; fail=1; wall150=nan; }
"$app" "${args[@]}" -o "$work/resumed" --resume >> "$work/resumed.log" 2>&1 || { echo "FAIL resumed part"; cat "$work/resumed.log"; fail=1; }
grep -q "resumed from .*checkpoint_0000000150.bin (step 150" "$work/resumed.log" || { echo "FAIL did not resume from step 150"; fail=1; }
files=$(cd "$work/straight" && ls *.csv *.h5 *.xdmf)
for f in $files; do
  cmp -s "$work/straight/$f" "$work/resumed/$f" || { echo "FAIL $f differs"; fail=1; }
done
diff <(grep -v '"wall_time\|"command_line\|"resumed_from_time_s' "$work/straight/summary.json") \
  <(grep -v '"wall_time\|"command_line\|"resumed_from_time_s' "$work/resumed/summary.json") || { echo "FAIL summary.json differs"; fail=1; }
# The cost per simulated second counts the simulated time of this invocation only: the resumed
# run says where it started (the checkpoint's t, as printed on resuming), the straight one 0.
t_resume=$(sed -n 's/.*resumed from .*(step 150, t = \([0-9.e+-]*\) s).*/\1/p' "$work/resumed.log")
/usr/bin/python3 - "$work" "$t_resume" "$wall150" <<'PY' || fail=1
import json, math, sys
work, t, w150 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
a = json.load(open(f"{work}/straight/summary.json"))
b = json.load(open(f"{work}/resumed/summary.json"))
ok = a["resumed_from_time_s"] == 0.0 and abs(b["resumed_from_time_s"] - t) <= 1e-8 * max(1.0, t)
ok = ok and abs(b["wall_time_per_simulated_second_s"] * (b["end_time_s"] - t) - b["wall_time_s"]) <= 1e-6 * b["wall_time_s"]
if not ok:
    print(f"FAIL resumed_from_time_s / cost: straight {a['resumed_from_time_s']}, resumed "
          f"{b['resumed_from_time_s']} (log: {t}), {b['wall_time_per_simulated_second_s']} s/s")
    sys.exit(1)
# The whole run's wall time: a fresh run's is this call's; a resumed one adds the first leg's.
if not (a["wall_time_total_s"] == a["wall_time_s"] and w150 > 0 and
        abs(b["wall_time_total_s"] - (w150 + b["wall_time_s"])) <= 1e-9 * b["wall_time_total_s"]):
    print(f"FAIL wall_time_total_s: straight {a['wall_time_total_s']} (call {a['wall_time_s']}), "
          f"resumed {b['wall_time_total_s']} (first leg {w150} + call {b['wall_time_s']})")
    sys.exit(1)
PY
n_bin=$(ls "$work"/resumed/checkpoints/*.bin | wc -l); n_rec=$(ls "$work"/resumed/checkpoints/*.bin.json | wc -l)
[ "$n_bin" -eq "$n_rec" ] || { echo "FAIL $n_bin checkpoints but $n_rec wall-time records (a pruned one's left over?)"; fail=1; }
echo "ok bridge_scour stopped at step 150 and resumed: $(echo $files | wc -w) output files byte-identical"

# Extend by resume: a run to 1 s resumed with --end-time 2.2 (past the paper's 1.8 s) equals the
# straight 2.2 s run, every output byte for byte and the same set of files (the 1 s report and
# its deck field dropped); a run to 1.5 s cannot be extended to 2.2 s (the 1 s mean before the
# new end began before its checkpoint): exit 4, a message naming the shortest extension, and
# its outputs untouched.
small=(--set discretisation.dx=0.1 --set bridge.reservoir_length=3.0 --set bridge.gate_to_deck=1.0
       --set bridge.downstream_length=1.5 --set bridge.deck_length=1.0 -q)
"$app" "${small[@]}" --end-time 2.2 -o "$work/long" > "$work/long.log" 2>&1 || { echo "FAIL long run"; fail=1; }
"$app" "${small[@]}" --end-time 1.0 -o "$work/extended" > "$work/extended.log" 2>&1 || { echo "FAIL 1 s run"; fail=1; }
[ -e "$work/extended/deck_field_t1.csv" ] || { echo "FAIL the 1 s run has no deck field at its end"; fail=1; }
"$app" "${small[@]}" --end-time 2.2 -o "$work/extended" --resume >> "$work/extended.log" 2>&1 || { echo "FAIL extension"; cat "$work/extended.log"; fail=1; }
diff <(cd "$work/long" && ls) <(cd "$work/extended" && ls) || { echo "FAIL the extended run's files differ"; fail=1; }
for f in $(cd "$work/long" && ls *.csv *.h5 *.xdmf); do
  cmp -s "$work/long/$f" "$work/extended/$f" || { echo "FAIL extended $f differs"; fail=1; }
done
diff <(grep -v '"wall_time\|"command_line\|"resumed_from_time_s' "$work/long/summary.json") \
  <(grep -v '"wall_time\|"command_line\|"resumed_from_time_s' "$work/extended/summary.json") || { echo "FAIL extended summary.json differs"; fail=1; }
"$app" "${small[@]}" --end-time 1.5 -o "$work/short" > /dev/null 2>&1 || { echo "FAIL 1.5 s run"; fail=1; }
cp -r "$work/short" "$work/short.before"
rc=0; "$app" "${small[@]}" --end-time 2.2 -o "$work/short" --resume > "$work/short.log" 2>&1 || rc=$?
[ "$rc" -eq 4 ] || { echo "FAIL too short an extension: exit $rc, expected 4"; fail=1; }
grep -q "cannot extend the run from t = .* to 2.2 s: .*extend to at least 2.4" "$work/short.log" || { echo "FAIL message: $(cat "$work/short.log")"; fail=1; }
diff -r -x run.log "$work/short" "$work/short.before" > /dev/null || { echo "FAIL the refused extension changed the outputs"; fail=1; }
echo "ok bridge_scour extended from 1 s to 2.2 s = the straight 2.2 s run; 1.5 s -> 2.2 s refused, outputs untouched"
exit $fail
