#!/usr/bin/env bash
# scour_sweep on a Slurm cluster (docs/bridge.md, "Sweeps"): a job array with one task per case,
# then the same script without --array, after the array, merges. scripts/scour_sweep_submit.sh
# submits both in one command (and, run again, resumes what a time limit stopped):
#
#   scripts/scour_sweep_submit.sh --time=12:00:00 -- --config configs/scour_sweep.toml --output out/sweep
#
# By hand (what the wrapper does):
#   args="--config configs/scour_sweep.toml --output out/scour_sweep"   # plus any --set key=value
#   n=$(build/bin/scour_sweep $args --list | wc -l)                     # 15 for the paper's grid
#   jid=$(sbatch --parsable --array=0-$((n - 1)) scripts/scour_sweep.slurm $args)
#   sbatch --dependency=afterany:$jid --output=scour_sweep-merge-%j.out scripts/scour_sweep.slurm $args
#
# - The arguments are scour_sweep's, the same for both submissions: array task K runs
#   `scour_sweep ARGS --case K --threads $SLURM_CPUS_PER_TASK`; a job that is not an array task
#   runs `scour_sweep ARGS --merge` (sweep.csv, the table in its output file, plots).
# - Time limit: --signal=B:USR1@300 has Slurm send SIGUSR1 to scour_sweep 5 minutes before the
#   limit; it passes it on to the case, which writes a checkpoint and exits (exit code 5, the
#   case "interrupted" in sweep.csv). Resubmitting resumes every interrupted case from its
#   checkpoint (a case killed without warning resumes from its last periodic checkpoint,
#   checkpoint.wall_interval of the scene) and runs only the cases that are not finished.
# - afterany: the merge runs even if some cases failed or were interrupted, and lists them (its
#   exit code is then 4).
# - Memory: a case needs about 1 kB per particle (the bridge scene at dx = 4 cm: 80 MB; at the
#   paper's 5 mm, about 2 GB): raise --mem for finer spacings.
# - Submit from the repository root (relative paths are taken from the submission folder), or set
#   SCOUR_SWEEP to the scour_sweep executable. The output folder must be on a file system that
#   every node sees.
# - More threads per case: sbatch --cpus-per-task=4 ...; at most 4 cases at once: --array=0-14%4.
#   Each case's own log is OUT/case_K_.../bridge_scour.log; the job's output file has the
#   progress lines.
#SBATCH --job-name=scour_sweep
#SBATCH --cpus-per-task=1
#SBATCH --ntasks=1
#SBATCH --time=04:00:00
#SBATCH --mem=4G
#SBATCH --output=%x-%A_%a.out
#SBATCH --signal=B:USR1@300
set -euo pipefail
exe=${SCOUR_SWEEP:-${SLURM_SUBMIT_DIR:-$PWD}/build/bin/scour_sweep}
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
  threads=${SLURM_CPUS_PER_TASK:-1}
  export OMP_NUM_THREADS=$threads
  # exec: scour_sweep is the batch shell itself, so the B: signal reaches it.
  exec "$exe" "$@" --case "$SLURM_ARRAY_TASK_ID" --threads "$threads"
fi
exec "$exe" "$@" --merge
