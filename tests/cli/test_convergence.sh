#!/usr/bin/env bash
# convergence: a 3-level ladder of the dry dam break, coarse and short (dp = 0.04, 0.03, 0.02 m
# to 0.1 s, a few seconds on one thread), with the knobs: convergence.csv has a row per level
# with the particle count growing as dp shrinks and finite errors, the observed order is a number
# or an explicit flag in summary.json and on the terminal, knobs.csv and the PNG exist; --reuse
# measures the finished runs again without running them; bad
# input (a bad --dx list, a bad --set, a non-empty folder) gives one line and the documented
# exit code, and writes nothing.
#   test_convergence.sh CONVERGENCE WORK_DIR
set -u
app=$1; work=$2
rm -rf "$work"; mkdir -p "$work"
fail=0
py=python3; [ -x /usr/bin/python3 ] && py=/usr/bin/python3
# The coarse levels need a wider domain for the tank's 3 wall layers (3 x 4 cm > 10 cm).
dom=(--set 'domain.min=[-0.2, -0.2]' --set 'domain.max=[1.8, 0.9]')

# expect CODE CMD...: CMD must exit with CODE (output in $work/last.out, last.err).
source "$(dirname "${BASH_SOURCE[0]}")/expect.sh"
one_line() {  # the error is one line and contains $1
  [ "$(wc -l < "$work/last.err")" -eq 1 ] || { echo "FAIL: not one line:"; cat "$work/last.err"; fail=1; }
  grep -qF -- "$1" "$work/last.err" || { echo "FAIL: error does not mention '$1':"; cat "$work/last.err"; fail=1; }
}

out=$work/out
if expect 0 "$app" dam_break --dp 0.04,0.03,0.02 --end-time 0.1 --threads 1 --knobs \
    --output "$out" "${dom[@]}"; then
  cat "$work/last.out"
  for f in convergence.csv knobs.csv summary.json cost_accuracy.png dp_0.04/run.json \
           dp_0.02/timeseries.csv knob_cfl_0.1_dp_0.02/run.json knob_kernel_wendland_c2_dp_0.02/run.json; do
    [ -s "$out/$f" ] || { echo "FAIL: no $f"; fail=1; }
  done
  [ "$(head -c 8 "$out/cost_accuracy.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
    { echo "FAIL: cost_accuracy.png is not a PNG"; fail=1; }
  # The terminal: a table with units, the order (a number or a flag), the precision note.
  grep -q "dp \[m\]" "$work/last.out" && grep -q "wall \[s\]" "$work/last.out" ||
    { echo "FAIL: no table with units"; fail=1; }
  grep -qE "observed order p = [0-9.]+|oscillatory|divergent|undetermined" "$work/last.out" ||
    { echo "FAIL: no observed order or flag on the terminal"; fail=1; }
  grep -q "float vs double: not offered" "$work/last.out" || { echo "FAIL: no precision note"; fail=1; }
  grep -q "level 3/3 dp = 0.02 m: done" "$work/last.out" || { echo "FAIL: no progress lines"; fail=1; }
  "$py" - "$out" <<'PY' || fail=1
import csv, json, math, os, sys
d = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(d, "convergence.csv"))))
assert len(rows) == 3, rows
assert [float(r["dp_m"]) for r in rows] == [0.04, 0.03, 0.02], rows
n = [int(r["particles"]) for r in rows]
assert 0 < n[0] < n[1] < n[2], n
for r in rows:
    assert r["status"] == "ok", r
    for k in ("steps", "wall_time_s", "particle_steps_per_s", "front_x_t0.1s_m",
              "front_error_rms_m", "front_error_rms_over_a"):
        v = float(r[k])
        assert math.isfinite(v) and v > 0, (k, r)
    # particle-steps/s = particles x 2 evaluations x steps / wall time
    pps = 2 * int(r["particles"]) * int(r["steps"]) / float(r["wall_time_s"])
    assert abs(float(r["particle_steps_per_s"]) / pps - 1) < 1e-4, r
    assert abs(float(r["front_error_rms_m"]) - 0.25 * float(r["front_error_rms_over_a"])) < 1e-8
    assert abs(float(r["end_time_s"]) - 0.1) < 1e-9, r
    assert 0.25 < float(r["front_x_t0.1s_m"]) < 0.6, r   # the column has started to spread
s = json.load(open(os.path.join(d, "summary.json")))
assert s["case"] == "dam_break" and s["reference"]["kind"] == "experiment", s["reference"]
assert len(s["levels"]) == 3
st = s["convergence"][0]
assert st["available"] is True and st["dp_m"] == [0.02, 0.03, 0.04], st
assert st["kind"] in ("monotone", "oscillatory", "divergent", "undetermined", "not_converged"), st
if st["kind"] == "monotone":
    assert isinstance(st["observed_order"], float) and st["observed_order"] > 0, st
    assert st["gci_fine_m"] > 0, st
else:
    assert st["observed_order"].startswith("not defined"), st
    assert st["gci_fine_m"] is None, st
assert "double" in s["precision"]
k = list(csv.DictReader(open(os.path.join(d, "knobs.csv"))))
assert [(r["knob"], r["value"]) for r in k] == [("baseline", "cubic_spline, cfl 0.2"),
    ("kernel", "wendland_c2"), ("cfl", "0.1"), ("cfl", "0.3"), ("cells_per_support", "2"),
    ("sort_interval", "10"), ("skin", "0"), ("integrator", "leapfrog")], k
assert all(r["status"] == "ok" and float(r["dp_m"]) == 0.02 for r in k), k
assert k[0]["folder"] == "dp_0.02"            # the baseline is the finest level, not rerun
steps = {r["value"]: int(r["steps"]) for r in k[2:4]}
# The neighbour knobs (5x5 cells, the cell grid re-sorted every 10 steps, the cell grid without
# the Verlet list) sum the same pairs in another order: the front moves by round-off only.
front = next(c for c in k[0] if c.startswith("front_x_t"))
for r in k[4:7]:
    assert abs(float(r[front]) - float(k[0][front])) < 1e-6, (r, k[0])
# The leapfrog takes the acoustic limit's steps (to 1%: c and |v| of its own state) and keeps
# the front within dx / 10.
assert abs(int(k[7]["steps"]) - int(k[0]["steps"])) <= 0.01 * int(k[0]["steps"]), (k[7], k[0])
assert abs(float(k[7][front]) - float(k[0][front])) < 0.002, (k[7], k[0])
assert steps["0.1"] > int(k[0]["steps"]) > steps["0.3"], steps   # a smaller CFL takes more steps
cfg = json.load(open(os.path.join(d, "knob_kernel_wendland_c2_dp_0.02", "run.json")))["config"]
assert cfg["discretisation"]["kernel"] == "wendland_c2" and cfg["discretisation"]["dx"] == 0.02
print("ok: convergence.csv, summary.json, knobs.csv")
PY
fi

# --reuse: the same runs are measured again, not rerun, here at another front time.
if expect 0 "$app" dam_break --dp 0.04,0.03,0.02 --end-time 0.1 --threads 1 --knobs --reuse \
    --front-time 0.05 --output "$out" "${dom[@]}"; then
  [ "$(grep -c "finished earlier with the same scene: reused" "$work/last.out")" -eq 10 ] ||
    { echo "FAIL: --reuse did not reuse the 10 runs"; cat "$work/last.out"; fail=1; }
  head -1 "$out/convergence.csv" | grep -q "front_x_t0.05s_m" || { echo "FAIL: no front at 0.05 s"; fail=1; }
fi
expect 2 "$app" dam_break --dp 0.04,0.03,0.02 --end-time 0.1 --front-time 0.5 --output "$work/bad_t" \
  "${dom[@]}" && one_line "after the end time"

# The same folder again: refused (3) unless --overwrite, and left alone.
expect 3 "$app" dam_break --dp 0.04,0.03,0.02 --end-time 0.1 --output "$out" "${dom[@]}" &&
  one_line "not empty"
[ -s "$out/convergence.csv" ] || { echo "FAIL: a refused run touched $out"; fail=1; }

# Bad --dx lists (given with the old spelling --dp, an alias): usage errors (1), one line naming
# the problem as --dx, nothing written.
for bad in "0.04,abc,0.02" "0.04,0.02" "0.04,-0.02,0.01" "0.04,0.02,0.02" ""; do
  if expect 1 "$app" dam_break --dp "$bad" --output "$work/bad_dp"; then
    one_line "--dx"
  fi
  [ -e "$work/bad_dp" ] && { echo "FAIL: --dp '$bad' wrote $work/bad_dp"; fail=1; rm -rf "$work/bad_dp"; }
done
expect 1 "$app" dam_break --dx 0.04,abc,0.02 --output "$work/bad_dp" && one_line "'abc' is not a number"
expect 1 "$app" dam_break --dx 0.04,0.02 --output "$work/bad_dp" && one_line "at least 3"
# An unknown case is a usage error; a spacing the scene refuses, or a bad key, a scene error (2).
expect 1 "$app" no_case --dp 0.04,0.02,0.01 --output "$work/bad_case" || true
expect 2 "$app" dam_break --dx 0.04,0.02,0.01 --output "$work/bad_dx" &&
  one_line "the run at dp = 0.04 m of --dx"
expect 2 "$app" dam_break --dp 3,2,1 --output "$work/bad_dx" "${dom[@]}" && one_line "discretisation.dx"
expect 2 "$app" dam_break --dp 0.04,0.03,0.02 --output "$work/bad_key" --set numerics.cfll=0.1 &&
  one_line "numerics.cfll"
expect 1 "$app" dam_break --dp 0.04,0.03,0.02 --output "$work/bad_key" --set discretisation.dx=0.1 &&
  one_line "list the spacings in --dx"
for d in bad_case bad_dx bad_key bad_t; do
  [ -e "$work/$d" ] && { echo "FAIL: an error wrote $work/$d"; fail=1; }
done
[ $fail -eq 0 ] && echo "ok convergence"
exit $fail
