#!/usr/bin/env bash
# scour_sweep over the near field with an inflow section per opening height ('inflows'): each
# case is fed by its own hb's section (summary.json's inflow, sweep.json's inflows by hb), and
# the section decides what enters (two constant sections of the same depth, the second twice as
# fast: depth x velocity x time of water each, within one column of particles); a sweep file whose
# inflows do not match its opening heights, name a missing file, or a --set of bridge.inflow
# beside them is refused naming the key, exit 2, nothing written.
set -eu
app=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work/sections"
out=$work/out
fail() { echo "FAIL: $*"; exit 1; }
# Two constant sections: 0.6 m deep, 0.5 and 1.0 m/s, for 0.6 s.
for name in slow:0.5 fast:1.0; do
  printf 'time_s,depth_m,velocity_m_per_s\n0,0.6,%s\n1.0,0.6,%s\n' "${name#*:}" "${name#*:}" \
    > "$work/sections/${name%%:*}.csv"
done
head='scene = "'$src'/configs/bridge_scour_nearfield.toml"
opening_heights = [0.4, 0.5]
sediment_densities = [1800]
set = ["discretisation.dx=0.08", "time.end=0.6", "output.snapshots=false",
       "bridge.gate_to_deck=1.0", "bridge.near_field=2.0", "bridge.downstream_length=1.5"]'
printf '%s\ninflows = ["sections/slow.csv", "sections/fast.csv"]\n' "$head" > "$work/sweep.toml"

expect_refused() {  # expect_refused WHAT KEY FILE [ARGS...]
  local what=$1 key=$2 file=$3; shift 3
  set +e; "$app" --config "$file" --output "$work/bad" "$@" > "$work/err.txt" 2>&1; rc=$?; set -e
  [ "$rc" -eq 2 ] || fail "$what: exit $rc: $(cat "$work/err.txt")"
  grep -q "$key" "$work/err.txt" || fail "$what: the error does not name $key: $(cat "$work/err.txt")"
  [ ! -e "$work/bad" ] || fail "$what wrote $work/bad"
}
printf '%s\ninflows = ["sections/slow.csv"]\n' "$head" > "$work/short.toml"
expect_refused "one section for two opening heights" "key 'inflows': 1 paths for 2" "$work/short.toml"
printf '%s\ninflows = ["sections/slow.csv", "sections/none.csv"]\n' "$head" > "$work/missing.toml"
expect_refused "a missing section" "key 'inflows\[1\]': no such file" "$work/missing.toml"
expect_refused "--set bridge.inflow beside inflows" "inflows" "$work/sweep.toml" \
  --set 'bridge.inflow="x.csv"'

# From the sweep file's folder with relative paths: the sections are read from there, not from
# the scene's folder (configs/), where a relative bridge.inflow would be looked for.
app=$(realpath "$app")
(cd "$work" && "$app" --config sweep.toml --output out --jobs 2 > log.txt 2>&1) ||
  { cat "$work/log.txt"; fail "the near-field sweep failed"; }
/usr/bin/python3 - "$out" "$work/sections" <<'PY'
import csv, json, os, sys
out, sections = sys.argv[1:3]
rows = list(csv.DictReader(open(os.path.join(out, "sweep.csv"))))
assert [r["status"] for r in rows] == ["ok", "ok"], rows
want = {"0.4": os.path.join(sections, "slow.csv"), "0.5": os.path.join(sections, "fast.csv")}
mass = {}
for r in rows:
    s = json.load(open(os.path.join(out, r["folder"], "summary.json")))
    hb = f"{s['opening_height_m']:g}"
    assert os.path.samefile(s["inflow"], want[hb]), (hb, s["inflow"])
    assert s["mass_balance_relative_error"] < 1e-12 and s["particles_lost"] == 0, s
    mass[hb] = s["mass_in_water_kg_per_m"]
sj = json.load(open(os.path.join(out, "sweep.json")))
assert {hb: os.path.realpath(p) for hb, p in sj["inflows"].items()} == \
    {hb: os.path.realpath(p) for hb, p in want.items()}, sj["inflows"]
# What enters is depth x velocity x time x rho: 0.6 m x 0.5 (1.0) m/s x 0.6 s x 1000 kg/m^3 =
# 180 (360) kg/m, to within one column of particles entering (0.6 m x 0.08 m x 1000 kg/m^3 =
# 48 kg/m): each case's own section, not the other's (180 kg/m apart)
for hb, u in (("0.4", 0.5), ("0.5", 1.0)):
    assert abs(mass[hb] - 0.6 * u * 0.6 * 1000.0) <= 48.0, (hb, mass)
ratio = mass["0.5"] / mass["0.4"]
print(f"ok: each case fed by its hb's section; inflow mass {mass['0.4']:.0f} / {mass['0.5']:.0f} kg/m (x{ratio:.2f})")
PY
echo "PASS"
