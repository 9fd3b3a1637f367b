#!/usr/bin/env bash
# Bad input: a malformed TOML file, an unknown key, a negative particle spacing and a block
# outside the domain each give a one-line error naming the problem, exit code 2, and write
# nothing into the output folder.
set -u
run=$1
work=$2
rm -rf "$work"; mkdir -p "$work"
fail=0

good='[domain]
min = [0.0, 0.0]
max = [1.0, 1.0]
[time]
end = 0.01
[discretisation]
dx = 0.05
[phases.water]
c0 = 10.0
[[blocks]]
phase = "water"
min = [0.2, 0.2]
max = [0.6, 0.6]'

check() {  # name, file content, text the error must contain
  local name=$1 text=$2 expect=$3
  local f="$work/$name.toml" out="$work/out_$name"
  printf '%s\n' "$text" > "$f"
  "$run" "$f" --output "$out" > "$work/$name.stdout" 2> "$work/$name.stderr"
  local rc=$?
  local lines
  lines=$(wc -l < "$work/$name.stderr")
  if [ "$rc" -ne 2 ]; then echo "FAIL $name: exit code $rc, expected 2"; fail=1; fi
  if [ "$lines" -ne 1 ]; then echo "FAIL $name: $lines lines on stderr, expected 1"; cat "$work/$name.stderr"; fail=1; fi
  if ! grep -qF -- "$expect" "$work/$name.stderr"; then echo "FAIL $name: error does not mention '$expect'"; cat "$work/$name.stderr"; fail=1; fi
  if ! grep -qF -- "$f" "$work/$name.stderr"; then echo "FAIL $name: error does not name the file"; fail=1; fi
  if [ -e "$out" ] && [ -n "$(ls -A "$out")" ]; then echo "FAIL $name: wrote into $out"; fail=1; fi
  echo "ok $name: $(cat "$work/$name.stderr")"
}

check malformed "${good/\[time\]/[time}" "$work/malformed.toml"
check unknown_key "${good/dx = 0.05/dx = 0.05
dxx = 0.1}" "dxx"
check negative_dx "${good/dx = 0.05/dx = -0.05}" "discretisation.dx"
check block_outside "${good/max = \[0.6, 0.6\]/max = [1.6, 0.6]}" "blocks[0]"

# The good scene runs (so the failures above are the bad keys, not the template).
"$run" <(printf '%s\n' "$good") --output "$work/out_good" -q > /dev/null 2>&1 || { echo "FAIL good scene did not run"; fail=1; }
[ -f "$work/out_good/run.json" ] || { echo "FAIL good scene wrote no run.json"; fail=1; }
exit $fail
