#!/usr/bin/env bash
# Runs sph_bench over dp = 0.01, 0.005, 0.001 m on 1 and 2 threads and prints the table of
# docs/performance.md (particle-steps/s count every force evaluation: 2 per symplectic step).
# usage: benchmarks/run_benchmarks.sh [BUILD_DIR]   (JSON of each run is kept in BUILD_DIR/bench)
set -euo pipefail
build=${1:-build}
out="$build/bench"
mkdir -p "$out"
printf '| dp [m] | particles | threads | steps | particle-steps/s | pair interactions/s | neighbours/particle | ms/step: grid | sort | eos+walls | continuity+momentum | integrate |\n'
printf '|---|---|---|---|---|---|---|---|---|---|---|---|\n'
for dp in 0.01 0.005 0.001; do
  case $dp in 0.01) steps=200 ;; 0.005) steps=100 ;; 0.001) steps=10 ;; esac
  for t in 1 2; do
    f="$out/dp${dp}_t${t}.json"
    "$build/bin/sph_bench" --dp "$dp" --threads "$t" --steps "$steps" --warmup 2 --json > "$f"
    /usr/bin/python3 - "$f" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print(f"| {r['dp_m']} | {r['particles']} | {r['threads']} | {r['steps']} | {r['particle_steps_per_second']:.3e} | "
      f"{r['pair_interactions_per_second']:.3e} | {r['interactions_per_particle']:.1f} | {r['ms_per_step_grid']:.2f} | {r['ms_per_step_sort']:.2f} | "
      f"{r['ms_per_step_eos_walls']:.2f} | {r['ms_per_step_continuity_momentum']:.2f} | {r['ms_per_step_integrate']:.2f} |")
PY
  done
done
