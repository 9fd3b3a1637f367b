#!/usr/bin/env bash
# scour_sweep under Slurm: a private one-node cluster (munged with a fresh key, slurmctld and
# slurmd from a slurm.conf in a temporary folder, free ports), then
#  1. the 2 x 2 sweep of test_scour_sweep.sh submitted by hand as a job array with
#     scripts/scour_sweep.slurm (one task at a time: --array=0-3%1), the merge as a dependent job,
#     sweep.csv checked;
#  2. the time limit: a sweep over a further axis (the friction angle, 2 cases of about 67 s)
#     submitted with scripts/scour_sweep_submit.sh under a 1-minute limit with the warning signal
#     (--signal=B:USR1@25: Slurm signals the task 5-35 s after it starts), then submitted again
#     with a 10-minute limit until the merge succeeds; every case must have been interrupted and
#     resumed, and the merged
#     sweep.csv (apart from runtime_s) and every case's CSV outputs must equal an uninterrupted
#     local run of the same sweep, byte for byte.
# Every daemon this test starts is stopped by its pid whatever happens. If Slurm cannot be
# started, the test fails and says why. Needs root and the Debian packages slurm-wlm and munge
# (scripts/install_deps.sh).
set -eu
app=$1; src=$2; work=$3
fail() { echo "FAIL: $*"; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "needs root (it starts munged, slurmctld and slurmd); run as root"
for c in munged mungekey munge unmunge slurmctld slurmd sbatch sinfo scontrol scancel; do
  command -v "$c" > /dev/null ||
    fail "$c is not installed: scripts/install_deps.sh installs slurm-wlm and munge"
done
# A clean environment: nothing of an enclosing Slurm job leaks into the test cluster's jobs.
for v in $(env | grep -o '^SLURM_[A-Z_]*' || true); do unset "$v"; done

rm -rf "$work"; mkdir -p "$work"
tmp=$(mktemp -d /tmp/scour_sweep_slurm.XXXXXX)
chmod 755 "$tmp"  # munged wants every folder above its socket searchable by all
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log"
pids=() jobs_submitted=()

cleanup() {
  set +e
  if [ ${#jobs_submitted[@]} -gt 0 ]; then scancel "${jobs_submitted[@]}" 2> /dev/null; sleep 1; fi
  for ((k = ${#pids[@]} - 1; k >= 0; k--)); do kill "${pids[k]}" 2> /dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$p" 2> /dev/null
  done
  mkdir -p "$work/slurm_logs"
  cp -r "$tmp/log/." "$tmp/slurm.conf" "$work/slurm_logs/" 2> /dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM HUP
# Each daemon runs in the foreground under `timeout`, a last guard should this script be killed
# with SIGKILL (ctest's timeout): they end after 10 minutes at the latest. Killing `timeout`
# passes the signal on to the daemon.
guard="timeout --kill-after=10 600"
show_logs() { for f in "$tmp"/log/* "$tmp"/munge/*.log; do [ -f "$f" ] && { echo "== $f"; tail -20 "$f"; }; done; }

# munged with a fresh key and its own socket.
mungekey --create --keyfile="$tmp/munge/munge.key" || fail "mungekey could not create a key"
chmod 400 "$tmp/munge/munge.key"
sock=$tmp/munge/munge.socket
$guard munged -F --key-file="$tmp/munge/munge.key" --socket="$sock" \
  --pid-file="$tmp/munge/munged.pid" --seed-file="$tmp/munge/munged.seed" \
  --log-file="$tmp/munge/munged.log" > "$tmp/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do [ -S "$sock" ] && break; sleep 0.1; done
munge -S "$sock" -n | unmunge -S "$sock" > /dev/null 2>&1 ||
  { show_logs; fail "munged did not start (its log is above)"; }

# Two free ports for slurmctld and slurmd.
read -r port_ctld port_d < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
# The node's memory as Slurm may use it (90% of the machine's): the script asks for --mem.
mem_mb=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
cat > "$tmp/slurm.conf" <<EOF
ClusterName=scoursweeptest
SlurmctldHost=localhost
SlurmctldPort=$port_ctld
SlurmdPort=$port_d
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$tmp/slurm.conf
$guard slurmctld -D -f "$SLURM_CONF" > "$tmp/log/slurmctld.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do scontrol ping 2> /dev/null | grep -q "is UP" && break; sleep 0.2; done
scontrol ping 2> /dev/null | grep -q "is UP" || { show_logs; fail "slurmctld did not come up"; }
$guard slurmd -D -N localhost -f "$SLURM_CONF" > "$tmp/log/slurmd.out" 2>&1 &
pids+=($!)
state=""
for _ in $(seq 150); do
  state=$(sinfo -h -n localhost -o %T 2> /dev/null || true)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || { show_logs; fail "the node did not become idle (state '$state')"; }
echo "slurm: up (slurmctld port $port_ctld, slurmd port $port_d)"

# The sweep: a job array, one case at a time, and the merge after it.
cat > "$work/sweep.toml" <<EOF
scene = "$src/configs/bridge_scour.toml"
opening_heights = [0.3, 0.5]
sediment_densities = [1800, 2000]
set = ["discretisation.dx=0.1", "time.end=0.1", "output.snapshots=false",
       "bridge.reservoir_length=3.0", "bridge.gate_to_deck=1.0", "bridge.downstream_length=1.5",
       "bridge.deck_length=1.0"]
EOF
args=(--config "$work/sweep.toml" --output "$work/out")
n=$("$app" "${args[@]}" --list | wc -l)
[ "$n" -eq 4 ] || fail "--list gave $n cases"
export SCOUR_SWEEP=$app
SECONDS=0
jid=$(sbatch --parsable --chdir="$work" --array=0-$((n - 1))%1 --mem=1G "$src/scripts/scour_sweep.slurm" \
  "${args[@]}") || fail "sbatch of the array failed"
jobs_submitted+=("$jid")
mid=$(sbatch --parsable --chdir="$work" --dependency=afterany:"$jid" \
  --mem=1G --output="$work/scour_sweep-merge-%j.out" "$src/scripts/scour_sweep.slurm" "${args[@]}") ||
  fail "sbatch of the merge failed"
jobs_submitted+=("$mid")
echo "slurm: array job $jid, merge job $mid"
job_state() { scontrol show job -o "$1" 2> /dev/null | grep -o 'JobState=[A-Z_]*' | head -1 | cut -d= -f2; }
# wait_job JOB TRIES: polls every 0.2 s until the job has ended; its final state in $st.
wait_job() {
  st=""
  for _ in $(seq "$2"); do
    st=$(job_state "$1")
    case "$st" in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) return ;; esac
    sleep 0.2
  done
}
wait_job "$mid" 900
echo "slurm: merge job $st after $SECONDS s"
for f in "$work"/scour_sweep-*.out; do echo "== $f"; cat "$f"; done
[ "$st" = COMPLETED ] || { show_logs; fail "merge job ended $st"; }
for k in 0 1 2 3; do
  grep -q "case $k .* finished in" "$work/scour_sweep-${jid}_$k.out" || fail "array task $k did not run case $k"
done
grep -q "4 of 4 cases done" "$work/scour_sweep-merge-$mid.out" || fail "the merge job did not merge 4 cases"

# --merge again, here, and the same checks as the local test.
"$app" "${args[@]}" --merge
/usr/bin/python3 - "$work/out" <<'PY'
import csv, math, os, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(os.path.join(out, "sweep.csv"))))
cols = list(rows[0])
assert cols[:3] == ["case", "hb_m", "rho_s_kg_per_m3"], cols
assert "max_scour_depth_final_m" in cols and "runtime_s" in cols and "status" in cols, cols
assert [(r["hb_m"], r["rho_s_kg_per_m3"], r["status"]) for r in rows] == [
    ("0.3", "1800", "ok"), ("0.5", "1800", "ok"), ("0.3", "2000", "ok"), ("0.5", "2000", "ok")], rows
for r in rows:
    assert math.isfinite(float(r["max_scour_depth_final_m"])), r
    assert float(r["runtime_s"]) > 0, r
for p in ("scour_vs_hb.png", "scour_vs_rho.png"):
    assert os.path.getsize(os.path.join(out, p)) > 0, p
PY
echo "scour_sweep under Slurm: job array and merge: ok"

# 2. The time limit. The reference runs here, uninterrupted, while Slurm runs the same sweep.
cat > "$work/limit.toml" <<EOF
scene = "$src/configs/bridge_scour.toml"
set = ["discretisation.dx=0.1", "time.end=84.0", "output.snapshots=false",
       "bridge.reservoir_length=3.0", "bridge.gate_to_deck=1.0", "bridge.downstream_length=1.5",
       "bridge.deck_length=1.0"]
[[axes]]
key = "phases.sand.friction_angle"
values = [30.0, 35.0]
EOF
largs=(--config "$work/limit.toml" --output "$work/limit")
"$app" --config "$work/limit.toml" --output "$work/reference" --jobs 2 -q > "$work/reference.log" 2>&1 &
ref_pid=$!
pids+=($ref_pid)
SECONDS=0
done_ok=""
# The first submission under a 1-minute limit (the cases, 67 s each on one thread beside two
# other jobs here with the bridge's leapfrog, 99 s with the earlier symplectic default, are
# signalled 5-35 s after they start, before they can finish on a machine up to 1.8x faster);
# the next ones with the script's own --signal and a 10-minute limit, so they finish.
for round in 1 2 3; do
  limit=(--time=10)
  [ "$round" -eq 1 ] && limit=(--time=1 --signal=B:USR1@25)
  sub=$(cd "$work" && bash "$src/scripts/scour_sweep_submit.sh" "${limit[@]}" --mem=1G -- \
    "${largs[@]}") || fail "scour_sweep_submit.sh failed: $sub"
  echo "$sub"
  case "$sub" in *"cases of the sweep are finished"*) done_ok=1; break ;; esac
  ajid=$(sed -n 's/.*array job \([0-9]*\):.*/\1/p' <<< "$sub")
  amid=$(sed -n 's/.*merge job \([0-9]*\) after it.*/\1/p' <<< "$sub")
  [ -n "$ajid" ] && [ -n "$amid" ] || fail "no job ids in the wrapper's output"
  jobs_submitted+=("$ajid" "$amid")
  wait_job "$amid" 1500
  echo "slurm: round $round: merge job $st after $SECONDS s"
  case "$st" in
    COMPLETED) done_ok=1; break ;;
    FAILED) ;;  # exit 4: a case was interrupted; submit again
    *) show_logs; fail "merge job of round $round ended $st" ;;
  esac
done
for f in "$work"/limit/slurm/*.out; do echo "== $f"; cat "$f"; done
[ -n "$done_ok" ] || fail "the sweep was not finished after 3 submissions"
wait "$ref_pid" || { cat "$work/reference.log"; fail "the uninterrupted reference sweep failed"; }
for k in 0 1; do
  log=$(ls "$work"/limit/case_${k}_*/bridge_scour.log)
  grep -q -- "--resume" "$log" || fail "case $k was never resumed (its log: $log)"
done
grep -l "interrupted after" "$work"/limit/slurm/scour_sweep-*_*.out > /dev/null ||
  fail "no array task says its case was interrupted by the time limit's signal"
/usr/bin/python3 - "$work/reference" "$work/limit" <<'PY' || fail "the resumed sweep differs from the uninterrupted one"
import csv, filecmp, os, sys
ref, lim = sys.argv[1:]
def rows(d):
    r = list(csv.DictReader(open(os.path.join(d, "sweep.csv"))))
    for x in r:
        x.pop("runtime_s")
    return r
a, b = rows(ref), rows(lim)
assert [x["status"] for x in b] == ["ok", "ok"], b
assert a == b, f"merged sweep.csv differs from the uninterrupted one:\n{a}\n{b}"
assert [x["phases.sand.friction_angle"] for x in b] == ["30", "35"], b
for x in b:
    fr, fl = os.path.join(ref, x["folder"]), os.path.join(lim, x["folder"])
    for f in sorted(os.listdir(fr)):
        if f.endswith(".csv"):
            assert filecmp.cmp(os.path.join(fr, f), os.path.join(fl, f), shallow=False), \
                f"{x['folder']}/{f} differs from the uninterrupted run"
print("slurm: time limit: merged sweep.csv and every case's CSV equal the uninterrupted run")
PY
echo "scour_sweep under Slurm: ok"
