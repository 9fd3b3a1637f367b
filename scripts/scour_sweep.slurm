#!/usr/bin/env bash
# scour_sweep on a Slurm cluster (docs/bridge.md, "Sweeps"): a job array with one task per case,
# then the same script without --array, after the array, merges.
#
#   args="--config configs/scour_sweep.toml --output out/scour_sweep"   # plus any --set key=value
#   n=$(build/bin/scour_sweep $args --list | wc -l)                     # 15 for the paper's grid
#   jid=$(sbatch --parsable --array=0-$((n - 1)) scripts/scour_sweep.slurm $args)
#   sbatch --dependency=afterany:$jid scripts/scour_sweep.slurm $args
#
# - The arguments are scour_sweep's, the same for both submissions: array task K runs
#   `scour_sweep ARGS --case K --threads-per-case $SLURM_CPUS_PER_TASK`; a job that is not an
#   array task runs `scour_sweep ARGS --merge` (sweep.csv, the table in its slurm-JOBID.out, plots).
# - afterany: the merge runs even if some cases failed, and lists them (its exit code is then 4).
#   Resubmitting the array re-runs only the cases that are not finished.
# - Submit from the repository root (relative paths are taken from the submission folder), or set
#   SCOUR_SWEEP to the scour_sweep executable. The output folder must be on a file system that
#   every node sees.
# - More threads per case: sbatch --cpus-per-task=4 ...; at most 4 cases at once: --array=0-14%4.
#   Each case's own log is OUT/case_K_.../bridge_scour.log; Slurm's slurm-JOBID_K.out has the
#   progress lines.
#SBATCH --job-name=scour_sweep
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
set -euo pipefail
exe=${SCOUR_SWEEP:-${SLURM_SUBMIT_DIR:-$PWD}/build/bin/scour_sweep}
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
  threads=${SLURM_CPUS_PER_TASK:-1}
  export OMP_NUM_THREADS=$threads
  exec "$exe" "$@" --case "$SLURM_ARRAY_TASK_ID" --threads-per-case "$threads"
fi
exec "$exe" "$@" --merge
