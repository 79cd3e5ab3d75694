#!/usr/bin/env bash
# nutate on a real Slurm (docs/scale-out.md): starts munged, slurmctld and slurmd on this machine
# with a configuration written into the build directory (one node, no cgroups, ports of its own),
# submits a 16-point sweep's sweep.sbatch (8 array tasks of 2 points) and a 4-chunk render as a job
# array followed by the concat as a dependent job, waits with sbatch --wait, gathers, and checks
# that the results equal a serial --jobs 1 run byte for byte but for the wall time, and that the
# joined video decodes, has the whole render's frames and is within 45 dB of it. A daemon that
# cannot start fails the test with its log: it is never skipped. The daemons stop on exit.
set -uo pipefail
: "${NUTATE:?}" "${NUTATE_BUILD_DIR:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
fail=0
D="$NUTATE_BUILD_DIR/slurm-test"
rm -rf "$D"; mkdir -p "$D"/{munge,state,spool,log,work}; chmod 700 "$D/munge"; chmod 755 "$D"
pids=()
stop() {
    for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done
    for p in "${pids[@]}"; do wait "$p" 2> /dev/null; done
}
trap stop EXIT
die() { echo "FAILED: $1"; for f in "$D"/log/*.log; do echo "---- $f"; tail -n 30 "$f"; done; exit 1; }
for tool in munged slurmctld slurmd sbatch sinfo; do command -v $tool > /dev/null || die "$tool is not installed (scripts/bootstrap installs slurm-wlm and munge)"; done

head -c 1024 /dev/urandom > "$D/munge/key"; chmod 400 "$D/munge/key"
munged -F --force --socket="$D/munge/sock" --key-file="$D/munge/key" --pid-file="$D/munge/pid" \
    --log-file="$D/log/munged.log" --seed-file="$D/munge/seed" > "$D/log/munged.out" 2>&1 & pids+=($!)
for i in $(seq 50); do [ -S "$D/munge/sock" ] && break; sleep 0.1; done
[ -S "$D/munge/sock" ] || die "munged did not start"

port=$((20000 + RANDOM % 20000))
cat > "$D/slurm.conf" << CONF
ClusterName=nutatetest
SlurmctldHost=$(hostname -s)(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$D/munge/sock
CredType=cred/munge
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid
SlurmdPidFile=$D/slurmd.pid
SlurmctldLogFile=$D/log/slurmctld.log
SlurmdLogFile=$D/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmdTimeout=60
KillWait=5
MinJobAge=600
NodeName=nutatenode NodeAddr=127.0.0.1 NodeHostname=$(hostname -s) CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$D/slurm.conf"
slurmctld -D -i -f "$SLURM_CONF" > "$D/log/slurmctld.out" 2>&1 & pids+=($!)
slurmd -D -N nutatenode -f "$SLURM_CONF" > "$D/log/slurmd.out" 2>&1 & pids+=($!)
for i in $(seq 60); do [ "$(sinfo -h -o %t 2> /dev/null)" = idle ] && break; sleep 0.5; done
[ "$(sinfo -h -o %t 2> /dev/null)" = idle ] || die "the node did not come up idle ($(sinfo -h -o %t 2>&1))"
echo "ok   munged, slurmctld and slurmd up: $(sinfo -h -o '%P %D %t %c CPUs' 2>&1)"

cd "$D/work"
plan() { "$NUTATE" sweep rw-static-imbalance --vary 'wheel.*.speed_rpm=2000:5000:4' \
    --vary 'wheel.*.static_imbalance=1e-7:1e-6:4' --log --vary scenario.duration=0.2 --max-tasks 8 --quiet "$@"; }
plan -o slurm && plan -o serial || die "planning the sweep failed"
nt_check 'grep -q "^#SBATCH --array=0-7$" slurm/sweep.sbatch' "16 points planned into 8 array tasks"
out=$(sbatch --parsable --wait slurm/sweep.sbatch 2>&1); rc=$?
sweep_job=${out%%;*}
echo "   sweep array job $sweep_job: $(ls slurm/logs | tr '\n' ' ')"
nt_check '[ $rc -eq 0 ] && [ "$(ls slurm/logs | wc -l)" -eq 8 ]' "sbatch --wait sweep.sbatch: the array $sweep_job ran its 8 tasks (exit $rc)"
"$NUTATE" sweep serial --jobs 1 --quiet
strip() { mkdir -p "$2"; for f in "$1"/results/*.json; do grep -v '"wall_s"' "$f" > "$2/$(basename "$f")"; done; }
strip slurm s1; strip serial s2
nt_check '[ "$(ls s1 | wc -l)" -eq 16 ] && diff -r s1 s2 > /dev/null' "the 16 results under Slurm equal a serial --jobs 1 run byte for byte but wall_s"
"$NUTATE" gather slurm -o slurm.csv && "$NUTATE" gather serial -o serial.csv
col=$(head -1 slurm.csv | tr ',' '\n' | grep -n '^wall_s$' | cut -d: -f1)
nt_check '[ -n "$col" ] && diff <(cut -d, -f"$col" --complement slurm.csv) <(cut -d, -f"$col" --complement serial.csv) > /dev/null' "the gathered tables agree but for wall_s"

opts="retrograde --fps 10 --duration 4 --quiet" # the default size: tests/test_chunks.sh says why
cat > chunks.sbatch << JOB
#!/bin/bash
#SBATCH --job-name=nutate-chunks
#SBATCH --array=1-4
#SBATCH --output=$D/work/chunk_%A_%a.log
exec "$NUTATE" render $opts --chunk "\$SLURM_ARRAY_TASK_ID/4" -o "$D/work/part\$SLURM_ARRAY_TASK_ID.mp4"
JOB
chunk_job=$(sbatch --parsable chunks.sbatch 2>&1)
concat_out=$(sbatch --parsable --wait --dependency=afterok:"$chunk_job" --output="$D/work/concat_%j.log" \
    --wrap "\"$NUTATE\" concat $D/work/part1.mp4 $D/work/part2.mp4 $D/work/part3.mp4 $D/work/part4.mp4 -o $D/work/joined.mp4" 2>&1); rc=$?
echo "   chunk array job $chunk_job, concat job ${concat_out%%;*}: $(ls chunk_*.log concat_*.log 2> /dev/null | tr '\n' ' ')"
nt_check '[ $rc -eq 0 ] && [ -s joined.mp4 ]' "the 4-chunk array $chunk_job and the dependent concat ${concat_out%%;*} made joined.mp4"
"$NUTATE" render $opts -o whole.mp4
frames=$("$NUTATE" render $opts --plan | python3 -c "import json, sys; print(json.load(sys.stdin)['frames'])")
n=$(ffprobe -v error -select_streams v -count_frames -show_entries stream=nb_read_frames -of csv=p=0 joined.mp4)
nt_check '[ -z "$(ffmpeg -v error -i joined.mp4 -f null - 2>&1)" ] && [ "$n" = "$frames" ]' "the joined video decodes without error, $n frames of $frames"
"$NUTATE" compare whole.mp4 joined.mp4 --min-psnr 45 > psnr.txt; rc=$?
nt_check '[ $rc -eq 0 ]' "every frame within 45 dB of the whole render: $(grep -i psnr psnr.txt | head -1)"
[ $fail -eq 0 ] || die "see above"
exit $fail
