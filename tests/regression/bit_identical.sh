#!/usr/bin/env bash
# Bit-identity regression: runs one reference case and compares every output it writes (each
# snapshot, timeseries.csv, the app's own CSV files and summary.json without the fields that
# change from run to run) byte for byte with the checksums stored in checksums.sha256.
#   bit_identical.sh BIN_DIR CASE WORK [--update]
# CASE: dam_break (sph_run, configs/dam_break.toml to 0.38 s), zech (validate zech_dambreak to
# 0.5 s) or bridge (bridge_scour at dx = 8 cm to 1 s). A refactoring must leave these unchanged;
# a deliberate physics change updates them in the same commit:
#   tests/regression/bit_identical.sh build/bin CASE /tmp/bit_CASE --update   (for each CASE)
set -u
bin=$1
case=$2
work=$3
update=${4:-}
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
sums="$here/checksums.sha256"
rm -rf "$work"; mkdir -p "$work"
out="$work/$case"
case $case in
  dam_break) cmd=("$bin/sph_run" "$src/configs/dam_break.toml" --output "$out" -q) ;;
  zech) cmd=("$bin/validate" zech_dambreak --output "$out" --end-time 0.5 -q) ;;
  bridge) cmd=("$bin/bridge_scour" --output "$out" --set discretisation.dx=0.08 --end-time 1 -q) ;;
  *) echo "FAIL unknown case '$case' (dam_break, zech, bridge)"; exit 1 ;;
esac
"${cmd[@]}" --threads 1 > "$work/log" 2>&1 || { echo "FAIL ${cmd[*]}"; cat "$work/log"; exit 1; }

# summary.json without what differs between identical runs: wall times, build, command line,
# thread count (results do not depend on it: tests/validation/test_thread_independence.cpp).
strip_summary() {
  /usr/bin/python3 - "$1" <<'PY'
import json, sys
volatile = {"wall_time_s", "wall_time_total_s", "wall_time_per_simulated_second_s", "git_hash", "version",
            "command_line", "threads", "scene"}
def strip(v):
    if isinstance(v, dict):
        return {k: strip(x) for k, x in v.items() if k not in volatile}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
print(json.dumps(strip(json.load(open(sys.argv[1]))), indent=1))
PY
}
now="$work/now.sha256"
: > "$now"
(cd "$out" && find . -type f \( -name '*.h5' -o -name '*.csv' \) | sed 's|^\./||' | LC_ALL=C sort) |
  while read -r f; do
    echo "$(sha256sum < "$out/$f" | cut -c1-64)  $case/$f" >> "$now"
  done
if [ -f "$out/summary.json" ]; then
  echo "$(strip_summary "$out/summary.json" | sha256sum | cut -c1-64)  $case/summary.json" >> "$now"
fi
n=$(wc -l < "$now")
if [ "$update" = "--update" ]; then
  touch "$sums"
  { grep -v "  $case/" "$sums"; cat "$now"; } | LC_ALL=C sort -k2 > "$sums.new" && mv "$sums.new" "$sums"
  echo "updated $n checksums of case $case in $sums"
  exit 0
fi
want="$work/want.sha256"
grep "  $case/" "$sums" > "$want" || { echo "FAIL no stored checksums for case $case in $sums"; exit 1; }
if ! diff <(sort -k2 "$want") <(sort -k2 "$now") > "$work/diff"; then
  echo "FAIL case $case: outputs differ from the stored checksums (< stored, > now):"
  cat "$work/diff"
  echo "(a deliberate physics change: rerun with --update and commit checksums.sha256 with it)"
  exit 1
fi
echo "ok case $case: $n outputs byte-identical to the stored checksums"
