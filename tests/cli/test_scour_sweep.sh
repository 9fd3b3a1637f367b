#!/usr/bin/env bash
# scour_sweep in local mode on a 2 x 2 sweep of a tiny bridge scene (dx = 10 cm, 0.1 s, a 3 m
# reservoir): sweep.csv and both plots; a rerun killed after its first case, then rerun: finished
# cases are skipped, the cut-short one is run from scratch; a failing case (a fake bridge_scour
# that fails on one case) is reported with its exit code and log while the others finish; the
# report-time columns and changed settings (a fake bridge_scour that writes a summary); bad input
# exits 2 and writes nothing; a sweep stopped by SIGUSR1 exits 5 and its rerun resumes both cases
# to the straight sweep's outputs; the finished sweep extended to a later time.end equals the
# straight longer sweep. The one test that runs two simulations at once (--jobs 2).
set -eu
app=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
bridge=$(dirname "$app")/bridge_scour
out=$work/out
cat > "$work/sweep.toml" <<EOF
title = "test: 2 x 2"
scene = "$src/configs/bridge_scour.toml"
opening_heights = [0.3, 0.5]
sediment_densities = [1800, 2000]
set = ["discretisation.dx=0.1", "time.end=0.1", "output.snapshots=false",
       "bridge.reservoir_length=3.0", "bridge.gate_to_deck=1.0", "bridge.downstream_length=1.5",
       "bridge.deck_length=1.0"]
EOF
fail() { echo "FAIL: $*"; exit 1; }
expect_rc() {  # expect_rc RC LOG command...: runs it, checks its exit code
  local want=$1 log=$2; shift 2
  set +e; "$@" > "$log" 2>&1; local rc=$?; set -e
  [ "$rc" -eq "$want" ] || { cat "$log"; fail "expected exit $want, got $rc: $*"; }
}
check_csv() {  # check_csv OUT N_OK [FAILED_CASE]
  /usr/bin/python3 - "$@" <<'PY'
import csv, math, os, sys
out, n_ok = sys.argv[1], int(sys.argv[2])
failed = int(sys.argv[3]) if len(sys.argv) > 3 else None
rows = list(csv.DictReader(open(os.path.join(out, "sweep.csv"))))
cols = list(rows[0])
assert cols[:3] == ["case", "hb_m", "rho_s_kg_per_m3"], cols
assert "max_scour_depth_final_m" in cols and "runtime_s" in cols and "status" in cols, cols
assert len(rows) == 4, rows
assert [(r["hb_m"], r["rho_s_kg_per_m3"]) for r in rows] == [
    ("0.3", "1800"), ("0.5", "1800"), ("0.3", "2000"), ("0.5", "2000")], rows
assert sum(r["status"] == "ok" for r in rows) == n_ok, rows
for r in rows:
    if r["status"] == "ok":
        d = float(r["max_scour_depth_final_m"])
        assert math.isfinite(d) and abs(d) < 0.5, r
        assert float(r["runtime_s"]) > 0, r
        assert os.path.isfile(os.path.join(out, r["folder"], "summary.json")), r
    else:
        assert int(r["case"]) == failed and r["status"] == "failed", r
        assert r["exit_code"] == "4" and r["max_scour_depth_final_m"] == "", r
PY
}

# Bad input: one line naming the file, the key and the allowed range; exit 2; nothing written.
printf 'opening_heights = [0.3]\nsediment_densities = [1800]\nopening_height = [1]\n' > "$work/bad1.toml"
printf 'opening_heights = []\nsediment_densities = [1800]\n' > "$work/bad2.toml"
printf 'opening_heights = [0.3]\nsediment_densities = [1800, 0]\n' > "$work/bad3.toml"
for k in 1 2 3; do
  expect_rc 2 "$work/err$k.txt" "$app" --config "$work/bad$k.toml" --output "$work/bad"
  [ "$(wc -l < "$work/err$k.txt")" -eq 1 ] || fail "not one line: $(cat "$work/err$k.txt")"
done
grep -q "bad1.toml:3: key 'opening_height': unknown key" "$work/err1.txt" || fail "$(cat "$work/err1.txt")"
grep -q "bad2.toml:1: key 'opening_heights': empty list.*> 0 m" "$work/err2.txt" || fail "$(cat "$work/err2.txt")"
grep -q "bad3.toml:2: key 'sediment_densities\[1\]': 0 kg/m^3 is out of range: must be > 0" \
  "$work/err3.txt" || fail "$(cat "$work/err3.txt")"
expect_rc 2 "$work/err4.txt" "$app" --config "$work/sweep.toml" --output "$work/bad" --set time.end=-1
grep -q "key 'time.end'.*must be > 0" "$work/err4.txt" || fail "$(cat "$work/err4.txt")"
[ ! -e "$work/bad" ] || fail "bad input wrote $work/bad"

# --list: K hb rho_s folder.
"$app" --config "$work/sweep.toml" --list > "$work/list.txt"
[ "$(sed -n 4p "$work/list.txt")" = "3 0.5 2000 case_3_hb0.5_rho2000" ] || fail "$(cat "$work/list.txt")"

# The sweep, two cases at a time.
SECONDS=0
"$app" --config "$work/sweep.toml" --output "$out" --jobs 2 --threads-per-case 1 > "$work/run1.log"
echo "sweep of 4 cases, 2 at a time: $SECONDS s"
cat "$work/run1.log"
[ "$(grep -c "started" "$work/run1.log")" -eq 4 ] || fail "not 4 starts"
[ "$(grep -c "finished in" "$work/run1.log")" -eq 4 ] || fail "not 4 finishes"
grep -q "2 at a time with 1 thread each" "$work/run1.log" || fail "not 2 x 1"
# The progress line as cases finish: "k of N cases done, ETA ..." with a unit, the last without.
grep -qE "\] 1 of 4 cases done, ETA [0-9.]+ (s|min|h)$" "$work/run1.log" || fail "no progress line"
grep -qE "\] 4 of 4 cases done$" "$work/run1.log" || fail "no final progress line"
check_csv "$out" 4
test -s "$out/scour_vs_hb.png" && test -s "$out/scour_vs_rho.png" || fail "no plots"
for k in 0 1 2 3; do
  d=$(ls -d "$out"/case_${k}_*)
  for f in bridge_scour.log run.log status.json summary.json run.json scour_history.csv; do
    test -s "$d/$f" || fail "missing $d/$f"
  done
done
grep -q '"completed": true' "$out/case_0_hb0.3_rho1800/run.json" || fail "run.json not completed"
sum0=$(md5sum < "$out/case_0_hb0.3_rho1800/status.json")
sum2=$(md5sum < "$out/case_2_hb0.3_rho2000/status.json")

# A rerun killed partway: cases 1 and 3 are gone; the rerun (one at a time) is killed as soon as
# case 1 is done, while case 3 runs. Case 3 takes about 1 s: on a loaded machine the poll can
# miss that window, so the set-up is tried up to three times (what is tested is the rerun after
# a kill that did cut case 3 short).
for attempt in 1 2 3; do
  rm -rf "$out/case_1_hb0.5_rho1800" "$out/case_3_hb0.5_rho2000" "$out/case_3_hb0.5_rho2000.partial"
  "$app" --config "$work/sweep.toml" --output "$out" --jobs 1 --threads-per-case 1 \
    > "$work/run2.log" 2>&1 &
  pid=$!
  for _ in $(seq 600); do
    [ -e "$out/case_1_hb0.5_rho1800/status.json" ] && break
    sleep 0.1
  done
  kill "$pid"
  wait "$pid" || true
  [ -e "$out/case_3_hb0.5_rho2000" ] || break
  echo "attempt $attempt: case 3 finished before the kill (a loaded machine); again"
done
cat "$work/run2.log"
test -s "$out/case_1_hb0.5_rho1800/status.json" || fail "case 1 did not finish"
[ ! -e "$out/case_3_hb0.5_rho2000" ] || fail "case 3 finished before the kill, three times"
[ -d "$out/case_3_hb0.5_rho2000.partial" ] || fail "case 3 had not started: nothing cut short"
sleep 0.5
# The killed sweep's bridge_scour died with it (no process still writes into case 3's folder).
if grep -lsa "case_3_hb0[.]5_rho2000[.]partial" /proc/[0-9]*/cmdline; then fail "orphan bridge_scour"; fi

# The rerun with a bridge_scour that fails on case 3: the others are skipped, case 3 is reported
# with exit code and log, the sweep exits 4.
cat > "$work/failing_bridge_scour" <<EOF
#!/usr/bin/env bash
case " \$* " in
  *" bridge.opening_height=0.5 "*" phases.sand.rho0=2000.0 "*)
    echo "fake bridge_scour: failing on purpose" >&2; exit 4 ;;
esac
exec "$bridge" "\$@"
EOF
chmod +x "$work/failing_bridge_scour"
expect_rc 4 "$work/run3.log" "$app" --config "$work/sweep.toml" --output "$out" \
  --threads-per-case 1 --bridge-scour "$work/failing_bridge_scour"
cat "$work/run3.log"
[ "$(grep -c "finished earlier: skipped" "$work/run3.log")" -eq 3 ] || fail "not 3 skipped"
# The kill (SIGTERM) reached case 3 as it started: it checkpointed (resumed now) or, still
# starting, died before its first checkpoint (run again from scratch).
grep -Eq "case 3 .* started \((resuming from its checkpoint: it was interrupted|it was interrupted before its first checkpoint: re-running)\)" \
  "$work/run3.log" || fail "no re-run of case 3"
log3=$out/case_3_hb0.5_rho2000/bridge_scour.log
grep -qF "case 3 (hb = 0.5 m, rho_s = 2000 kg/m^3) FAILED (bridge_scour exited with code 4) after" "$work/run3.log" || fail "failure not reported"
grep -qF "log: $log3" "$work/run3.log" || fail "log path not reported"
grep -q "failing on purpose" "$log3" || fail "log lacks the failure"
grep -q '"status": "failed"' "$out/case_3_hb0.5_rho2000/status.json" || fail "status.json"
[ ! -e "$out/case_3_hb0.5_rho2000.partial" ] || fail "partial folder left"
check_csv "$out" 3 3
[ "$(md5sum < "$out/case_0_hb0.3_rho1800/status.json")" = "$sum0" ] || fail "case 0 was re-run"
[ "$(md5sum < "$out/case_2_hb0.3_rho2000/status.json")" = "$sum2" ] || fail "case 2 was re-run"

# The rerun with the real bridge_scour: only the failed case runs.
"$app" --config "$work/sweep.toml" --output "$out" --threads-per-case 1 > "$work/run4.log"
cat "$work/run4.log"
[ "$(grep -c "started" "$work/run4.log")" -eq 1 ] || fail "more than case 3 ran"
grep -q "case 3 .* started (it failed before: re-running)" "$work/run4.log" || fail "case 3 not re-run"
check_csv "$out" 4
[ "$(md5sum < "$out/case_0_hb0.3_rho1800/status.json")" = "$sum0" ] || fail "case 0 was re-run"

# The report-time columns, from a fake bridge_scour that writes summary.json at once (without the
# under-deck and time-averaged keys, whose columns stay empty): ordered by
# time, null values empty; a changed setting re-runs every case; --merge alone rewrites sweep.csv.
cat > "$work/fake_bridge_scour" <<'EOF'
#!/usr/bin/env bash
while [ $# -gt 0 ]; do [ "$1" = --output ] && out=$2; shift; done
mkdir -p "$out"
echo '{"completed": true}' > "$out/run.json"
echo '{"max_scour_depth_m_at_time_s": {"1.8": 0.01, "5": null, "10": 0.03}, "max_scour_depth_final_m": 0.04, "mean_scour_depth_m_before_time_s": {"1.8": 0.008, "5": null, "10": 0.025}}' > "$out/summary.json"
EOF
chmod +x "$work/fake_bridge_scour"
"$app" --config "$work/sweep.toml" --output "$work/fake" --bridge-scour "$work/fake_bridge_scour" -q
"$app" --config "$work/sweep.toml" --output "$work/fake" --bridge-scour "$work/fake_bridge_scour" \
  --set time.end=0.2 > "$work/run5.log"
[ "$(grep -c "started (its settings changed: re-running)" "$work/run5.log")" -eq 4 ] || fail "$(cat "$work/run5.log")"
rm "$work/fake/sweep.csv"
"$app" --config "$work/sweep.toml" --output "$work/fake" --set time.end=0.2 --merge > "$work/merge.log"
cat "$work/merge.log"
head -2 "$work/fake/sweep.csv"
[ "$(head -1 "$work/fake/sweep.csv")" = "case,hb_m,rho_s_kg_per_m3,max_scour_depth_t1.8s_m,max_scour_depth_t5s_m,max_scour_depth_t10s_m,max_scour_depth_final_m,runtime_s,status,exit_code,folder,mean_scour_depth_t1.8s_m,mean_scour_depth_t5s_m,mean_scour_depth_t10s_m,under_deck_max_scour_t1.8s_m,under_deck_max_scour_t5s_m,under_deck_max_scour_t10s_m,under_deck_mean_scour_t1.8s_m,under_deck_mean_scour_t5s_m,under_deck_mean_scour_t10s_m,under_deck_time_averaged_scour_t1.8s_m,under_deck_time_averaged_scour_t5s_m,under_deck_time_averaged_scour_t10s_m,time_averaged_scour_t1.8s_m,time_averaged_scour_t5s_m,time_averaged_scour_t10s_m,ensemble_member" ] || fail "columns"
sed -n 2p "$work/fake/sweep.csv" | grep -q "^0,0.3,1800,0.01,,0.03,0.04,[0-9.e-]*,ok,0,case_0_hb0.3_rho1800,0.008,,0.025,,,,,,,,,,,,,$" || fail "row"
# --merge with the old settings: every case is stale, the merge says so and exits 4.
expect_rc 4 "$work/merge2.log" "$app" --config "$work/sweep.toml" --output "$work/fake" --merge
[ "$(grep -c " stale$" "$work/merge2.log")" -eq 4 ] || fail "$(cat "$work/merge2.log")"

# same_sweep A B: sweep.csv equal but for runtime_s, each case the same files, its CSVs equal.
same_sweep() {
  /usr/bin/python3 - "$1" "$2" <<'PY'
import csv, filecmp, os, sys
a, b = sys.argv[1:]
rows = lambda d: [{k: v for k, v in r.items() if k != "runtime_s"}
                  for r in csv.DictReader(open(os.path.join(d, "sweep.csv")))]
assert rows(a) == rows(b), (rows(a), rows(b))
for r in rows(b):
    fa, fb = os.path.join(a, r["folder"]), os.path.join(b, r["folder"])
    assert sorted(os.listdir(fa)) == sorted(os.listdir(fb)), r["folder"]
    for f in os.listdir(fa):
        if f.endswith(".csv"):
            assert filecmp.cmp(os.path.join(fa, f), os.path.join(fb, f), shallow=False), f
PY
}

# Stopped by a signal: SIGUSR1 (what Slurm's --signal=B:USR1 sends) once both cases are past
# their start; each case checkpoints, the sweep exits 5 with the cases "interrupted"; the rerun
# resumes them and ends with the outputs of an uninterrupted sweep, byte for byte.
sed 's/time.end=0.1/time.end=2.0/' "$work/sweep.toml" > "$work/long.toml"
printf 'opening_heights = [0.3]\n' >> "$work/long.toml"
sed -i '/^opening_heights = \[0.3, 0.5\]/d; s/^sediment_densities = .*/sediment_densities = [1800, 2000]/' "$work/long.toml"
"$app" --config "$work/long.toml" --output "$work/straight" -q || fail "the straight long sweep failed"
"$app" --config "$work/long.toml" --output "$work/stopped" > "$work/stop1.log" 2>&1 &
pid=$!
for _ in $(seq 600); do
  n0=$(cat "$work"/stopped/case_0_*.partial/timeseries.csv 2> /dev/null | wc -l)
  n1=$(cat "$work"/stopped/case_1_*.partial/timeseries.csv 2> /dev/null | wc -l)
  [ "$n0" -gt 20 ] && [ "$n1" -gt 20 ] && break
  sleep 0.05
done
kill -USR1 "$pid"
rc=0; wait "$pid" || rc=$?
cat "$work/stop1.log"
[ "$rc" -eq 5 ] || fail "the stopped sweep exited $rc, expected 5"
[ "$(grep -c "interrupted after .*: checkpoint written, the next run resumes it" "$work/stop1.log")" -eq 2 ] ||
  fail "not both cases interrupted with a checkpoint (or one finished before the signal)"
[ "$(grep -c ",interrupted," "$work/stopped/sweep.csv")" -eq 2 ] || fail "sweep.csv does not say interrupted"
grep -q '"status": "interrupted"' "$work"/stopped/case_0_*.partial/status.json || fail "partial status.json"
"$app" --config "$work/long.toml" --output "$work/stopped" > "$work/stop2.log" 2>&1 || fail "the resumed sweep failed"
[ "$(grep -c "started (resuming from its checkpoint: it was interrupted)" "$work/stop2.log")" -eq 2 ] ||
  fail "the rerun did not resume both cases: $(cat "$work/stop2.log")"
same_sweep "$work/straight" "$work/stopped" || fail "the resumed sweep differs from the straight one"
# Extending the whole sweep: --set time.end=3.2 on the finished 2 s sweep continues each case
# from its final checkpoint and ends as a straight 3.2 s sweep, byte for byte.
"$app" --config "$work/long.toml" --output "$work/straight32" --set time.end=3.2 -q || fail "the straight 3.2 s sweep failed"
"$app" --config "$work/long.toml" --output "$work/stopped" --set time.end=3.2 > "$work/extend.log" 2>&1 || fail "the extended sweep failed"
[ "$(grep -c "started (extending it to the new time.end from its final checkpoint)" "$work/extend.log")" -eq 2 ] ||
  fail "the sweep did not extend both cases: $(cat "$work/extend.log")"
same_sweep "$work/straight32" "$work/stopped" || fail "the extended sweep differs from the straight one"
echo "scour_sweep local mode: ok"
