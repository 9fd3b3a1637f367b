#!/usr/bin/env bash
# Extending a finished run is exact: a dam break run to 0.05 s and then --resume'd with
# --end-time 0.1 equals a straight 0.1 s run byte for byte (every snapshot, snapshots.xdmf,
# timeseries.csv, the final checkpoint, run.json without its volatile keys), although the first
# run's last step was shortened to land on 0.05 s: its final checkpoint holds the state before
# that step. Also with the leapfrog, with a [checkpoint] interval whose multiple is the end time,
# and resumed a second time to the same end time (which changes nothing). A resumed leg's progress
# lines give the run's share done (from t = 0), not the leg's.
source "$(dirname "$0")/sph_run_test.sh"

same_record() {  # run.json of two runs without the keys that differ between identical runs
  /usr/bin/python3 - "$1" "$2" <<'PY'
import json, sys
volatile = {"wall_time_s", "wall_time_total_s", "checks_wall_time_s", "particle_steps_per_second", "start_time_utc",
            "command_line", "resumed"}
a, b = ({k: v for k, v in json.load(open(p)).items() if k not in volatile} for p in sys.argv[1:])
for k in sorted(set(a) | set(b)):
    if a.get(k) != b.get(k):
        print(f"  run.json key {k}: {a.get(k)!r} != {b.get(k)!r}")
sys.exit(a != b)
PY
}

case_() {  # name, --set ...
  local name=$1
  shift
  local sets=(--set discretisation.dx=0.02 "$@")
  local a="$work/${name}_straight" b="$work/${name}_extended" rc
  "$run" "$src/configs/dam_break.toml" "${sets[@]}" --end-time 0.1 -o "$a" -q > "$work/$name.a.log" 2>&1
  rc=$?
  [ "$rc" -eq 0 ] || { echo "FAIL $name: straight run exit code $rc"; cat "$work/$name.a.log"; fail=1; return; }
  "$run" "$src/configs/dam_break.toml" "${sets[@]}" --end-time 0.05 -o "$b" -q > "$work/$name.b.log" 2>&1
  rc=$?
  [ "$rc" -eq 0 ] || { echo "FAIL $name: 0.05 s run exit code $rc"; cat "$work/$name.b.log"; fail=1; return; }
  grep -q '"end_time_s": 0.05,' "$b/run.json" ||
    { echo "FAIL $name: the 0.05 s run did not end at exactly 0.05 s"; grep end_time "$b/run.json"; fail=1; }
  local t_last
  t_last=$(awk -F, 'END { print $1 }' "$b/timeseries.csv")
  [ "$t_last" = 0.05 ] || { echo "FAIL $name: last time-series row at t = $t_last, expected 0.05"; fail=1; }
  "$run" "$src/configs/dam_break.toml" "${sets[@]}" --end-time 0.1 --resume "$b" -q >> "$work/$name.b.log" 2>&1
  rc=$?
  [ "$rc" -eq 0 ] || { echo "FAIL $name: extension exit code $rc"; cat "$work/$name.b.log"; fail=1; return; }
  if [ "${repeat:-}" = 1 ]; then  # once more to the same end time: nothing changes
    "$run" "$src/configs/dam_break.toml" "${sets[@]}" --end-time 0.1 --resume "$b" -q >> "$work/$name.b.log" 2>&1 ||
      { echo "FAIL $name: second resume"; fail=1; }
  fi
  local f n=0
  # Every file but the records of the run (run.json, run.log) and of its wall time beside each
  # checkpoint (*.bin.json), which differ between identical runs.
  for f in $(cd "$a" && find . -type f ! -name run.json ! -name run.log ! -name '*.bin.json' | LC_ALL=C sort); do
    n=$((n + 1))
    cmp -s "$a/$f" "$b/$f" || { echo "FAIL $name: $f differs"; fail=1; }
  done
  [ "$(cd "$a" && ls snapshot_*.h5)" = "$(cd "$b" && ls snapshot_*.h5)" ] ||
    { echo "FAIL $name: other snapshots: $(ls "$a") / $(ls "$b")"; fail=1; }
  same_record "$a/run.json" "$b/run.json" || { echo "FAIL $name: run.json differs"; fail=1; }
  echo "ok $name: 0.05 s + --resume --end-time 0.1 = 0.1 s, byte-identical ($n files and run.json)"
}

progress_share() {  # the extension's progress lines say at least 50% (it starts at 0.05 of 0.1 s)
  local d="$work/progress" log="$work/progress.log"
  "$run" "$src/configs/dam_break.toml" --set discretisation.dx=0.02 --end-time 0.05 -o "$d" -q > "$log" 2>&1 ||
    { echo "FAIL progress: 0.05 s run"; fail=1; return; }
  "$run" "$src/configs/dam_break.toml" --set discretisation.dx=0.02 --set time.progress_interval=1e-6 \
    --end-time 0.1 --resume "$d" > "$log" 2>&1 || { echo "FAIL progress: extension"; fail=1; return; }
  local shares
  shares=$(sed -nE 's/.* s of 0\.1000 s \( *([0-9.]+)%\).*/\1/p' "$log")
  [ -n "$shares" ] || { echo "FAIL progress: no progress line"; cat "$log"; fail=1; return; }
  if echo "$shares" | awk '$1 < 50 || $1 > 100 { bad = 1 } END { exit !bad }'; then
    echo "FAIL progress: a resumed leg's share done outside 50-100%: $(echo "$shares" | head -3 | tr '\n' ' ')"
    fail=1
  else
    echo "ok progress: the resumed leg's $(echo "$shares" | wc -l) progress lines say $(echo "$shares" | head -1)% ... $(echo "$shares" | tail -1)%"
  fi
}

case_ water --set time.output_interval=0.02
case_ leapfrog --set time.output_interval=0.02 --set numerics.integrator='"leapfrog"'
repeat=1 case_ checkpoint_at_end --set time.output_interval=0.025 --set checkpoint.interval=0.025
progress_share
exit $fail
