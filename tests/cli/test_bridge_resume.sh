#!/usr/bin/env bash
# bridge_scour --resume: a coarse, short run stopped at --max-steps (exit 5) and resumed gives
# the same outputs, byte for byte, as the uninterrupted run: the time series, the scour history,
# the time-averaged bed shear, the profiles, the deck field, snapshots and XDMF index, and the
# same summary.json apart from wall time and command line.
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
/usr/bin/python3 - "$work" "$t_resume" <<'PY' || fail=1
import json, sys
work, t = sys.argv[1], float(sys.argv[2])
a = json.load(open(f"{work}/straight/summary.json"))
b = json.load(open(f"{work}/resumed/summary.json"))
ok = a["resumed_from_time_s"] == 0.0 and abs(b["resumed_from_time_s"] - t) <= 1e-8 * max(1.0, t)
ok = ok and abs(b["wall_time_per_simulated_second_s"] * (b["end_time_s"] - t) - b["wall_time_s"]) <= 1e-6 * b["wall_time_s"]
if not ok:
    print(f"FAIL resumed_from_time_s / cost: straight {a['resumed_from_time_s']}, resumed "
          f"{b['resumed_from_time_s']} (log: {t}), {b['wall_time_per_simulated_second_s']} s/s")
    sys.exit(1)
PY
echo "ok bridge_scour stopped at step 150 and resumed: $(echo $files | wc -w) output files byte-identical"
exit $fail
