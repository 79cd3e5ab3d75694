#!/usr/bin/env bash
# nutate — the scale-out figures (docs/benchmarks.md, "Sweeps and chunks"): run from the build
# directory, `bash ../bench/scale_out.sh [RUNS]`. Prints, with wall and CPU time (user + system of
# every process) and the load average before each part:
#   1. a 32-point sweep of 1 s rw-static-imbalance at --jobs 1 and --jobs 2, and their ratio;
#   2. the overhead per point beyond its own simulation: the sweep's wall time less the points'
#      own wall_s, over the points, plus the whole cost of a point of 1 ms simulated (analysis,
#      a 2001-sample run, the result file), locally and as one `nutate sweep --task` process;
#   3. gather of 10 000 results;
#   4. a 4-chunk render (four processes, one after the other) plus concat against the whole
#      render, in CPU time.
set -euo pipefail
NUTATE=${NUTATE:-$PWD/nutate}
runs=${1:-3}
W=$(mktemp -d); trap 'rm -rf "$W"' EXIT
cd "$W"
times_of() { # times_of CMD...: wall, user+sys of the command and its children
    /usr/bin/time -f "%e %U %S" "$@" 2>&1 > /dev/null | tail -1 | awk '{ printf "%.3f %.3f\n", $1, $2 + $3 }'
}
echo "CPU: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores"
plan() { "$NUTATE" sweep rw-static-imbalance --vary 'wheel.*.speed_rpm=3000:5000:8' \
    --vary 'wheel.*.static_imbalance=1e-7:1e-6:4' --vary scenario.duration=1 --quiet -o "$1"; }
echo; echo "1. 32 points of 1 s rw-static-imbalance (load: $(cut -d' ' -f1-3 /proc/loadavg))"
for r in $(seq "$runs"); do
    plan j1_$r; plan j2_$r
    read -r w1 c1 < <(times_of "$NUTATE" sweep j1_$r --jobs 1 --quiet)
    read -r w2 c2 < <(times_of "$NUTATE" sweep j2_$r --jobs 2 --quiet)
    echo "   run $r: --jobs 1 ${w1} s wall ${c1} s CPU; --jobs 2 ${w2} s wall ${c2} s CPU; speed-up $(python3 -c "print('%.2f' % ($w1 / $w2))")x (load $(cut -d' ' -f1 /proc/loadavg))"
done
echo; echo "2. overhead per point (load: $(cut -d' ' -f1-3 /proc/loadavg))"
own=$(python3 -c "import json, glob; print('%.3f' % sum(json.load(open(f))['wall_s'] for f in glob.glob('j1_$runs/results/*.json')))")
echo "   32 points at --jobs 1 (the last run above): $w1 s wall, the points' own wall_s summed $own s: $(python3 -c "print('%.1f' % (($w1 - $own) / 32 * 1000))") ms a point outside the points"
"$NUTATE" sweep rw-static-imbalance --vary scenario.duration=0.001:0.002:64 --quiet -o tiny
read -r wt ct < <(times_of "$NUTATE" sweep tiny --jobs 1 --quiet)
tiny_own=$(python3 -c "import json, glob; print('%.4f' % (sum(json.load(open(f))['wall_s'] for f in glob.glob('tiny/results/*.json')) / 64))")
echo "   64 points of 1-2 ms simulated, --jobs 1: $wt s wall, $ct s CPU: $(python3 -c "print('%.1f' % ($wt / 64 * 1000))") ms a point, of which $(python3 -c "print('%.1f' % ($tiny_own * 1000))") ms inside the point"
"$NUTATE" sweep rw-static-imbalance --vary scenario.duration=0.001:0.002:16 --quiet -o tasks
t0=$(date +%s.%N); for t in $(seq 0 15); do "$NUTATE" sweep tasks --task "$t" --quiet; done; t1=$(date +%s.%N)
echo "   16 such points as 16 \`nutate sweep DIR --task I\` processes: $(python3 -c "print('%.1f' % (($t1 - $t0) / 16 * 1000))") ms a point"
echo; echo "3. gather of 10 000 results (load: $(cut -d' ' -f1-3 /proc/loadavg))"
"$NUTATE" sweep rw-static-imbalance --vary 'wheel.*.speed_rpm=1000:6000:100' --vary 'wheel.*.static_imbalance=1e-7:1e-6:100' --quiet -o big
"$NUTATE" sweep big --task 0 --quiet
python3 - << 'PY'
import re
src = open("big/results/00000.json").read()
for i in range(1, 10000):
    open("big/results/%05d.json" % i, "w").write(re.sub(r'"index": 0,', '"index": %d,' % i, src, count=1))
PY
for r in $(seq "$runs"); do
    read -r wg cg < <(times_of "$NUTATE" gather big -o big.csv)
    echo "   run $r: $wg s wall, $cg s CPU, $(($(wc -l < big.csv) - 1)) rows"
done
echo; echo "4. a 4-chunk render plus concat against the whole render (load: $(cut -d' ' -f1-3 /proc/loadavg))"
opts=(direct-vs-retrograde --quiet)
for r in $(seq "$runs"); do
    read -r ww cw < <(times_of "$NUTATE" render "${opts[@]}" -o whole.mp4)
    cc=0; wc_=0
    for k in 1 2 3 4; do
        read -r w c < <(times_of "$NUTATE" render "${opts[@]}" --chunk $k/4 -o part$k.mp4)
        cc=$(python3 -c "print($cc + $c)"); wc_=$(python3 -c "print($wc_ + $w)")
    done
    read -r wj cj < <(times_of "$NUTATE" concat part1.mp4 part2.mp4 part3.mp4 part4.mp4 -o joined.mp4 --quiet)
    echo "   run $r: whole $ww s wall $cw s CPU; 4 chunks $wc_ s wall $cc s CPU + concat $wj s wall $cj s CPU: CPU ratio $(python3 -c "print('%.3f' % (($cc + $cj) / $cw))") (load $(cut -d' ' -f1 /proc/loadavg))"
done
