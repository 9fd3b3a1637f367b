#!/usr/bin/env bash
# Failures that say what happened (issue 17, item 7):
# - a scene too large for the machine (the dam break at dx = 1e-5 m) exits 2 (scene error) at
#   once, with one line naming discretisation.dx, and writes nothing (no output folder); so do
#   bridge_scour, scour_sweep, validate and convergence with --dx 1e-5;
# - a full disk (a 2 MB tmpfs as the output folder, filled with fallocate to leave a little room)
#   exits 4 with one line naming the file and "No space left on device", leaves no *.tmp file
#   anywhere, and run.json parses and says completed = false with the failure. The disk fills in
#   the checkpoint writer, in the snapshot writer, in the time series, and on a --resume of a
#   finished run (whose run.json said completed = true before).
# Mounting the tmpfs needs root: without it the full-disk cases are skipped (exit code 77, which
# ctest reports as skipped, not passed).
source "$(dirname "$0")/sph_run_test.sh"
scene=$src/configs/dam_break.toml

# --- the too-large scene ---
out=$work/too_large
"$run" "$scene" --set discretisation.dx=1e-5 -o "$out" -q > "$work/too_large.out" 2> "$work/too_large.err"
rc=$?
[ "$rc" -eq 2 ] || { echo "FAIL too-large scene: exit code $rc, expected 2"; fail=1; }
[ "$(wc -l < "$work/too_large.err")" -eq 1 ] && grep -q "discretisation.dx" "$work/too_large.err" ||
  { echo "FAIL too-large scene: not one line naming discretisation.dx:"; cat "$work/too_large.err"; fail=1; }
[ ! -e "$out" ] || { echo "FAIL too-large scene: wrote $(find "$out" | head -5)"; fail=1; }
[ "$fail" -eq 0 ] && echo "ok too-large scene: exit 2, nothing written: $(cat "$work/too_large.err")"
# The same in the other apps: bridge_scour, scour_sweep (each case's scene checked before any
# case runs), validate and convergence (each run of its ladder checked before any run starts).
for a in bridge_scour scour_sweep "validate zech_dambreak" "convergence dam_break"; do
  name=${a%% *}
  out=$work/too_large_$name
  dx=1e-5
  [ "$name" = convergence ] && dx=0.02,0.01,1e-5
  # shellcheck disable=SC2086  # the app and its case are two words
  rc=0; "$(dirname "$run")"/$a --dx $dx -o "$out" -q > /dev/null 2> "$work/too_large_$name.err" || rc=$?
  [ "$rc" -eq 2 ] || { echo "FAIL $a too-large scene: exit code $rc, expected 2"; fail=1; }
  [ "$(wc -l < "$work/too_large_$name.err")" -eq 1 ] && grep -q "discretisation.dx': 1e-05 m makes about .* particles, which need about .* GB" "$work/too_large_$name.err" ||
    { echo "FAIL $a too-large scene: not one line naming discretisation.dx and the memory:"; cat "$work/too_large_$name.err"; fail=1; }
  [ ! -e "$out" ] || { echo "FAIL $a too-large scene: wrote $(find "$out" | head -5)"; fail=1; }
done
[ "$fail" -eq 0 ] && echo "ok too-large scene in bridge_scour, scour_sweep, validate and convergence: exit 2, nothing written"

# --- the full disk ---
disk=$work/disk
mkdir -p "$disk"
if ! mount -t tmpfs -o size=2m tmpfs "$disk" 2> "$work/mount.err"; then
  echo "SKIP full-disk cases: cannot mount a tmpfs ($(cat "$work/mount.err")); they need root"
  [ "$fail" -eq 0 ] && exit 77
  exit 1
fi
trap 'umount "$disk"' EXIT

leave_free() {  # fill the tmpfs to leave $1 bytes free
  rm -f "$disk/fill"
  local avail
  avail=$(df --output=avail -B1 "$disk" | tail -1)
  [ "$avail" -gt "$1" ] && fallocate -l $((avail - $1)) "$disk/fill"
}

check_failure() {  # name, run folder, exit code: the exit code, the message, no litter, run.json
  local name=$1 dir=$2 rc=$3 err=$work/$1.err bad=0
  [ "$rc" -eq 4 ] || { echo "FAIL $name: exit code $rc, expected 4"; bad=1; }
  [ "$(wc -l < "$err")" -eq 1 ] && grep -q "^sph_run: error: .*'$dir/[^']*'.*No space left on device" "$err" ||
    { echo "FAIL $name: not one line naming a file in $dir and 'No space left on device':"; cat "$err"; bad=1; }
  local litter
  litter=$(find "$disk" -name '*.tmp')
  [ -z "$litter" ] || { echo "FAIL $name: left $litter"; bad=1; }
  /usr/bin/python3 - "$dir/run.json" <<'PY' || { echo "FAIL $name: run.json"; bad=1; }
import json, sys
r = json.load(open(sys.argv[1]))
if r.get("completed") is not False or "No space left on device" not in r.get("failure", ""):
    sys.exit(f"  completed = {r.get('completed')}, failure = {r.get('failure')}")
PY
  [ "$bad" -eq 0 ] || { fail=1; return; }
  echo "ok $name: exit $rc, no *.tmp, run.json completed = false: $(cut -c1-160 "$err")"
}

case_() {  # name, bytes left free, --set ...
  local name=$1 free=$2
  shift 2
  rm -rf "${disk:?}"/*
  leave_free "$free"
  "$run" "$scene" --set discretisation.dx=0.01 --end-time 1 "$@" -o "$disk/$name" -q \
    > "$work/$name.out" 2> "$work/$name.err"
  check_failure "$name" "$disk/$name" $?
}

# Checkpoints of 474 kB every 5 ms, no snapshots: the third one does not fit.
case_ checkpoint 1200000 --set output.snapshots=false --set checkpoint.interval=0.005
# Snapshots of 186 kB every 10 ms, no checkpoints.
case_ snapshot 1000000 --set time.output_interval=0.01 --set checkpoint.wall_interval=0
# A row every step and nothing else: the time series fills the disk.
case_ timeseries 60000 --set output.snapshots=false --set checkpoint.wall_interval=0 \
  --set time.timeseries_interval=0

# A finished run (run.json completed = true) extended on a full disk.
rm -rf "${disk:?}"/*
dir=$disk/resume
"$run" "$scene" --set discretisation.dx=0.02 --end-time 0.05 -o "$dir" -q > "$work/resume.out" 2>&1 ||
  { echo "FAIL resume: the first run failed"; cat "$work/resume.out"; fail=1; }
grep -q '"completed": true' "$dir/run.json" || { echo "FAIL resume: first run not completed"; fail=1; }
leave_free 0
"$run" "$scene" --set discretisation.dx=0.02 --end-time 0.1 --resume "$dir" -q \
  > "$work/resume.out" 2> "$work/resume.err"
check_failure resume "$dir" $?
exit $fail
