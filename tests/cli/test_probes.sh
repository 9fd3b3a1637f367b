#!/usr/bin/env bash
# [[probes]]: configs/hydrostatic.toml's probes read the settling tank's pressure, averaged over
# its last 0.5 s, within 1% of rho0 g (H - y) inside the water; the floor probe reads the fluid
# above the wall, whose kernel-weighted mean height lies below h, so it reads at most rho0 g h
# low (h / H = 3.25% at dx = 1 cm, h = 1.3 dx, H = 0.4 m), and the linear floor probe
# (interpolation = "linear") extrapolates to the wall within 1%; probes.csv has its units and one row per
# point and sample, and a run stopped by --max-steps and resumed writes the same probes.csv.
#   test_probes.sh SPH_RUN SOURCE_DIR WORK
set -eu
sph_run=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
scene=$src/configs/hydrostatic.toml
"$sph_run" "$scene" --output "$work/straight" --threads 1 -q > "$work/straight.log" 2>&1 ||
  { cat "$work/straight.log"; fail "sph_run exited $?"; }
[ -s "$work/straight/probes.csv" ] || fail "no probes.csv"
/usr/bin/python3 - "$work/straight/probes.csv" <<'PY' || exit 1
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
want = ["time_s", "probe", "point", "x_m", "y_m", "p_Pa", "vx_m_per_s", "vy_m_per_s", "kernel_sum", "neighbours"]
assert list(rows[0].keys()) == want, rows[0].keys()
times = sorted({float(r["time_s"]) for r in rows})
assert len(times) == 21 and abs(times[-1] - 1.0) < 1e-9, times  # every 0.05 s from 0 to 1 s
assert len(rows) == 21 * 8, len(rows)                           # 6 + 1 + 1 points per sample
rho0, g, H = 1000.0, 9.81, 0.4
# The mean over the last 0.5 s, as a pressure gauge's record is read: the tank still rings with
# its acoustic mode (+-1.5% at 1 s under this scene's light artificial viscosity).
late = {}
for r in rows:
    if float(r["time_s"]) >= 0.5 - 1e-9:
        late.setdefault((r["probe"], int(r["point"])), []).append(r)
worst = 0.0
for (probe, point), rs in sorted(late.items()):
    y = float(rs[0]["y_m"])
    p = sum(float(r["p_Pa"]) for r in rs) / len(rs)
    exact = rho0 * g * (H - y)
    err = abs(p - exact) / exact
    tol = 1.3 * 0.01 / H if probe == "floor" else 0.01  # floor: h / H, see the top
    print(f"  {probe}[{point}] y = {y:.3f} m: mean p over {len(rs)} samples {p:.1f} Pa, "
          f"rho0 g (H - y) = {exact:.1f} Pa, error {100 * err:.2f}%, kernel sum {rs[-1]['kernel_sum']}")
    assert err < tol, (probe, point, p, exact)
    if probe != "floor":
        worst = max(worst, err)
    if probe == "column":
        assert all(abs(float(r["kernel_sum"]) - 1) < 0.05 and abs(float(r["vy_m_per_s"])) < 0.05
                   for r in rs), rs
print(f"probes: worst error of the column and the linear floor probe {100 * worst:.2f}% (< 1%)")
PY
# Stopped after 500 steps and resumed: the same file, byte for byte.
"$sph_run" "$scene" --output "$work/split" --threads 1 -q --max-steps 500 > "$work/split.log" 2>&1 &&
  fail "a --max-steps stop should exit 5" || [ $? -eq 5 ] || fail "--max-steps exit code"
"$sph_run" "$scene" --resume "$work/split" --threads 1 -q >> "$work/split.log" 2>&1 ||
  { cat "$work/split.log"; fail "resume exited $?"; }
cmp "$work/straight/probes.csv" "$work/split/probes.csv" || fail "resumed probes.csv differs"
echo "probes: resumed probes.csv byte-identical"
