#!/usr/bin/env bash
# The one command-line dialect (issue 17, item 4), on every app: --version prints the version and
# exits 0; --help exits 0, names --config, --threads, --output, --set and --dx and ends with the
# exit codes; an unknown flag exits 1 with one line. Tiny runs of sph_run and bridge_scour keep
# their console in run.log (appended on --resume) and record host, start time, CPU, compiler and
# build in run.json; validate keeps run.log in its folder and each run folder; sph_bench takes
# --dx, the old --dp, --set and --output.
#   test_common_flags.sh BIN_DIR SOURCE_DIR WORK_DIR VERSION
set -u
bin=$1; src=$2; work=$3; version=$4
rm -rf "$work"; mkdir -p "$work"
fail=0
source "$(dirname "${BASH_SOURCE[0]}")/expect.sh"

for app in sph_run validate bridge_scour scour_sweep convergence sph_bench; do
  exe=$bin/$app
  if expect 0 "$exe" --version; then
    grep -qF "$version" "$work/last.out" || { echo "FAIL: $app --version: $(cat "$work/last.out")"; fail=1; }
  fi
  if expect 0 "$exe" --help; then
    for flag in --config --threads --output --set --dx --version; do
      grep -qE -- "(^|[ ,])$flag([ ,=]|$)" "$work/last.out" ||
        { echo "FAIL: $app --help does not list $flag"; fail=1; }
    done
    grep -q "^Exit codes:" "$work/last.out" || { echo "FAIL: $app --help lists no exit codes"; fail=1; }
    for line in "0  done" "1  bad command line" "2  scene"; do
      grep -q "^  $line" "$work/last.out" || { echo "FAIL: $app --help lacks exit code '$line'"; fail=1; }
    done
  fi
  case $app in  # the required arguments first, so that the flag is what is wrong
    validate) args=(granular_collapse --output "$work/x") ;;
    convergence) args=(dam_break --dx 0.04,0.02,0.01) ;;
    *) args=() ;;
  esac
  if expect 1 "$exe" "${args[@]}" --no-such-flag; then
    [ "$(wc -l < "$work/last.err")" -eq 1 ] || { echo "FAIL: $app bad flag: not one line"; cat "$work/last.err"; fail=1; }
    grep -q "^$app: error: .*--no-such-flag" "$work/last.err" || { echo "FAIL: $app bad flag: $(cat "$work/last.err")"; fail=1; }
  fi
done

# check_run DIR PROGRAM [LINE]: run.log exists and holds LINE (if given); run.json keeps its keys
# and has the new ones.
check_run() {
  test -e "$1/run.log" || { echo "FAIL: no $1/run.log"; fail=1; return; }
  if [ -n "${3:-}" ]; then
    grep -q "$3" "$1/run.log" || { echo "FAIL: $1/run.log lacks '$3':"; cat "$1/run.log"; fail=1; }
  fi
  /usr/bin/python3 - "$1/run.json" "$2" <<'PY' || fail=1
import json, re, sys
r = json.load(open(sys.argv[1]))
for k in ["program", "version", "git_hash", "scene", "command_line", "threads", "particles",
          "completed", "config", "host", "start_time_utc", "cpu_model", "compiler", "build_type",
          "build_flags", "build_native"]:
    assert k in r, f"{sys.argv[1]}: no {k}"
assert r["completed"] is True, (sys.argv[2], r["completed"])
assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", r["start_time_utc"]), r["start_time_utc"]
for k in ["host", "cpu_model", "compiler", "build_type"]:
    assert isinstance(r[k], str) and r[k], (k, r[k])
assert re.match(r"(GNU|Clang|AppleClang|IntelLLVM) \d", r["compiler"]), r["compiler"]
assert isinstance(r["build_flags"], str) and isinstance(r["build_native"], bool)
assert ("-march=native" in r["build_flags"]) == r["build_native"], r["build_flags"]
print(f"ok: {sys.argv[1]}: {r['host']}, {r['start_time_utc']}, {r['cpu_model']}, {r['compiler']}, "
      f"{r['build_type']} [{r['build_flags']}]")
PY
}

# sph_run: --config instead of the positional scene, --dx; stopped by --max-steps, then resumed:
# run.log holds both invocations.
run=$work/sph_run
if expect 5 "$bin/sph_run" --config "$src/configs/dam_break.toml" --dx 0.02 --end-time 0.05 \
     --output "$run" --max-steps 3 --threads 1; then
  grep -q "stopped at step 3" "$run/run.log" || { echo "FAIL: run.log lacks the stop"; fail=1; }
fi
if expect 0 "$bin/sph_run" "$src/configs/dam_break.toml" --dx 0.02 --end-time 0.05 --resume "$run"; then
  check_run "$run" sph_run "sph_run: done: "
  grep -q "stopped at step 3" "$run/run.log" || { echo "FAIL: --resume did not append to run.log"; fail=1; }
  /usr/bin/python3 -c "import json,sys; c=json.load(open(sys.argv[1]))['config']; assert c['discretisation']['dx'] == 0.02, c['discretisation']" "$run/run.json" || fail=1
fi
expect 1 "$bin/sph_run" "$src/configs/dam_break.toml" --config "$src/configs/dam_break.toml" --output "$work/both" &&
  { [ "$(wc -l < "$work/last.err")" -eq 1 ] || { echo "FAIL: scene twice: not one line"; fail=1; }; }
expect 1 "$bin/sph_run" --output "$work/none" && grep -q "SCENE" "$work/last.err" ||
  { echo "FAIL: no scene: $(cat "$work/last.err")"; fail=1; }

# bridge_scour: --dx, its summary line and progress in run.log (no -q: progress goes to the log).
if expect 0 "$bin/bridge_scour" --dx 0.16 --end-time 0.05 --output "$work/bridge" --threads 1; then
  check_run "$work/bridge" bridge_scour "bridge_scour: .* particles (dx = 0.16 m)"
  grep -q "outputs in $work/bridge" "$work/bridge/run.log" || { echo "FAIL: bridge run.log lacks the table"; fail=1; }
  grep -q '"dx_m": 0.16' "$work/bridge/summary.json" || { echo "FAIL: --dx 0.16 not applied"; fail=1; }
fi

# validate: --config (and its old name --scene), run.log in the case folder (its table) and in
# the run folders (empty with -q: nothing was printed during the runs).
for opt in --config --scene; do
  out=$work/validate$opt
  if expect 0 "$bin/validate" granular_collapse "$opt" "$src/configs/granular_collapse.toml" \
       --dx 0.02 --end-time 0.02 --output "$out" -q --threads 1; then
    grep -q "runout" "$out/run.log" || { echo "FAIL: validate $opt: $out/run.log lacks the table"; fail=1; }
    n=0
    for j in $(find "$out" -name run.json); do
      n=$((n + 1)); check_run "$(dirname "$j")" validate
    done
    [ "$n" -gt 0 ] || { echo "FAIL: validate $opt wrote no run folder"; fail=1; }
  fi
done

# sph_bench: --dx and the old --dp, --set, --output FILE.
for opt in --dx --dp; do
  if expect 0 "$bin/sph_bench" "$opt" 0.05 --threads 1 --steps 2 --warmup 0 --set numerics.cfl=0.2 \
       --output "$work/bench$opt.json"; then
    /usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1])); assert r['dp_m'] == 0.05 and r['steps'] == 2, r" \
      "$work/bench$opt.json" || fail=1
  fi
done
expect 0 "$bin/sph_bench" --config "$src/configs/dam_break.toml" --dx 0.02 --steps 2 --warmup 0 --json &&
  { grep -q '"dp_m": 0.02' "$work/last.out" || { echo "FAIL: sph_bench --config --dx"; fail=1; }; }
expect 1 "$bin/sph_bench" --config "$src/configs/dam_break.toml" --sediment || true

[ $fail -eq 0 ] && echo "ok: one dialect on every app; run.log and the run.json provenance written"
exit $fail
