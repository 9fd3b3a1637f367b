#!/usr/bin/env bash
# Runs sph_bench on the benchmark dam break (water only, and over a sand bed with --sediment) on
# 1 and 2 threads and prints the table of docs/performance.md. particle-steps/s count every force
# evaluation (2 per symplectic step). dp = 0.01 and 0.005 m are timed over 0.1 s of flow; the
# large cases (scaling with N, memory) over a few steps.
# usage: benchmarks/run_benchmarks.sh [BUILD_DIR] [--quick]   (JSON of each run: BUILD_DIR/bench)
# Run it on an idle machine: another busy process on the 2 cores halves the figures.
set -euo pipefail
build=${1:-build}
quick=${2:-}
out="$build/bench"
mkdir -p "$out"
printf '| case | dp [m] | particles | threads | steps | particle-steps/s | pair interactions/s | neighbours/particle | ms/step: grid | sort | eos+walls | rheology | continuity+momentum | integrate | peak RSS [B/particle] |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n'
runs="water:0.01 water:0.005 sediment:0.01 water:0.0014"
[ -z "$quick" ] && runs="$runs sediment:0.005"   # --quick: without it (about 8 of 15 min)
for run in $runs; do
  case=${run%%:*}
  dp=${run##*:}
  span="--sim-time 0.1"
  [ "$dp" = 0.0014 ] && span="--steps 4"
  flag=""
  [ "$case" = sediment ] && flag="--sediment"
  for t in 1 2; do
    f="$out/${case}_dp${dp}_t${t}.json"
    "$build/bin/sph_bench" --dx "$dp" --threads "$t" $span --warmup 2 $flag --json > "$f"
    /usr/bin/python3 - "$f" "$case" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"| {sys.argv[2]} | {r['dp_m']} | {r['particles']} | {r['threads']} | {r['steps']} | "
      f"{r['particle_steps_per_second']:.3e} | {r['pair_interactions_per_second']:.3e} | "
      f"{r['interactions_per_particle']:.1f} | {r['ms_per_step_grid']:.2f} | {r['ms_per_step_sort']:.2f} | "
      f"{r['ms_per_step_eos_walls']:.2f} | {r['ms_per_step_rheology']:.2f} | "
      f"{r['ms_per_step_continuity_momentum']:.2f} | {r['ms_per_step_integrate']:.2f} | "
      f"{r['peak_rss_bytes_per_particle']:.0f} |")
PY
  done
done
