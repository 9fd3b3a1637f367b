#!/usr/bin/env bash
# Submits a scour_sweep to Slurm in one command: a job array of the cases not yet finished and
# the merge after it (scripts/scour_sweep.slurm; docs/bridge.md, "Sweeps").
#
#   scripts/scour_sweep_submit.sh [SBATCH OPTIONS ...] -- SCOUR_SWEEP ARGUMENTS ...
#   scripts/scour_sweep_submit.sh --time=12:00:00 --mem=8G --max-parallel=4 -- \
#       --config configs/scour_sweep.toml --output out/scour_sweep --set time.end=20
#
# Options before "--" go to sbatch for both jobs (--time, --mem, --cpus-per-task, --partition,
# --account, ...), except --max-parallel=N (at most N cases at once: --array=...%N). Without
# "--", every argument is scour_sweep's. Run it again after a time limit or a failure: it submits
# only the cases that are not finished, and each interrupted case resumes from its checkpoint.
# The jobs' output files go to OUT/slurm/. SCOUR_SWEEP names the scour_sweep executable (default:
# build/bin/ of this repository, or bin/ of the installed prefix). Exit codes: 0 submitted (or
# nothing left to run: merged here), 1 usage, 2 the sweep is not valid (scour_sweep's message).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
usage() { sed -n '2,15p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit "${1:-1}"; }

sbatch_opts=() args=() max_parallel=""
if [[ " $* " == *" -- "* ]]; then
  while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    case "$1" in
      --max-parallel=*) max_parallel=${1#--max-parallel=} ;;
      -h | --help) usage 0 ;;
      --array* | -a) echo "scour_sweep_submit: error: $1: the array is the sweep's cases (use --max-parallel=N)" >&2; exit 1 ;;
      *) sbatch_opts+=("$1") ;;
    esac
    shift
  done
  shift
fi
args=("$@")
[ ${#args[@]} -gt 0 ] || usage 1
[[ -z "$max_parallel" || "$max_parallel" =~ ^[1-9][0-9]*$ ]] ||
  { echo "scour_sweep_submit: error: --max-parallel=$max_parallel: expected a positive integer" >&2; exit 1; }

exe=${SCOUR_SWEEP:-}
if [ -z "$exe" ]; then
  for c in "$here/../build/bin/scour_sweep" "$here/../../../bin/scour_sweep"; do
    [ -x "$c" ] && { exe=$c; break; }
  done
fi
[ -n "$exe" ] && [ -x "$exe" ] || exe=$(command -v scour_sweep || true)
[ -n "$exe" ] || { echo "scour_sweep_submit: error: no scour_sweep executable: build it or set SCOUR_SWEEP" >&2; exit 1; }
exe=$(cd "$(dirname "$exe")" && pwd)/$(basename "$exe")
command -v sbatch > /dev/null || { echo "scour_sweep_submit: error: sbatch not found: is this a Slurm login node?" >&2; exit 1; }

# The output folder, as scour_sweep reads it (default out/scour_sweep).
out=out/scour_sweep
for ((i = 0; i < ${#args[@]}; i++)); do
  case "${args[i]}" in
    --output | -o) out=${args[i + 1]:-$out} ;;
    --output=*) out=${args[i]#--output=} ;;
  esac
done

# The sweep checked here, before anything is submitted; then the cases still to run.
n=$("$exe" "${args[@]}" --list | wc -l) || exit 2
todo=$("$exe" "${args[@]}" --list-unfinished) || exit 2
if [ -z "$todo" ]; then
  echo "scour_sweep_submit: all $n cases of the sweep are finished in $out: merging here"
  exec "$exe" "${args[@]}" --merge
fi
mkdir -p "$out/slurm"
count=$(tr ',' '\n' <<< "$todo" | wc -l)
array=$todo${max_parallel:+%$max_parallel}
export SCOUR_SWEEP=$exe
jid=$(sbatch --parsable --array="$array" --output="$out/slurm/%x-%A_%a.out" "${sbatch_opts[@]}" \
  "$here/scour_sweep.slurm" "${args[@]}")
jid=${jid%%;*}
mid=$(sbatch --parsable --dependency=afterany:"$jid" --job-name=scour_sweep_merge \
  --output="$out/slurm/%x-%j.out" "${sbatch_opts[@]}" "$here/scour_sweep.slurm" "${args[@]}")
mid=${mid%%;*}
echo "scour_sweep_submit: array job $jid: $count of $n cases ($todo); merge job $mid after it"
echo "  progress: $out/slurm/scour_sweep-${jid}_K.out; the table: $out/slurm/scour_sweep_merge-$mid.out"
echo "  a case stopped by the time limit checkpoints; run this command again to resume it"
