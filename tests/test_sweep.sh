#!/usr/bin/env bash
# nutate sweep and gather (docs/scale-out.md): a grid planned, refused before anything runs when a
# key or a value is wrong (naming the point and the key), run at --jobs 2, by GNU parallel from
# jobs.txt and by --task, each giving results byte-identical to a serial --jobs 1 run but for the
# wall time; a re-run skips what is done; a failed point records why and runs again; gather
# refuses missing points unless --partial; the table read back by Python; the figure drawn.
set -uo pipefail
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
plan() { "$NUTATE" sweep rw-static-imbalance --vary 'wheel.*.speed_rpm=2000:5000:4' \
    --vary 'wheel.*.static_imbalance=3e-7,6.7e-7' --vary scenario.duration=0.2 --quiet "$@"; }
# results without their wall time, one file per point, for diff -r
strip() { mkdir -p "$2"; for f in "$1"/results/*.json; do grep -v '"wall_s"' "$f" > "$2/$(basename "$f")"; done; }

plan -o serial; nt_check '[ $? -eq 0 ] && [ -f serial/manifest.json ] && [ -f serial/sweep.sbatch ]' "plan writes the manifest and the Slurm script"
nt_check '[ "$(ls serial/points | wc -l)" -eq 8 ] && [ "$(wc -l < serial/jobs.txt)" -eq 8 ]' "8 points, 8 job lines"
nt_check 'grep -q "^speed_rpm = 3000$" serial/points/00002.ini && grep -q "^static_imbalance = 3e-07$" serial/points/00002.ini' "a point's ini has its values in place"
"$NUTATE" info serial/points/00007.ini --json > p7.json; nt_check '[ $? -eq 0 ]' "nutate reads a point's ini as it is"
plan -o serial 2> again.err; nt_check '[ $? -eq 2 ] && grep -q "already holds a sweep" again.err' "planning into a sweep directory is refused"

"$NUTATE" sweep rw-static-imbalance --vary wheel.2.no_such_key=1,2 -o bad1 2> bad1.err; rc=$?
nt_check '[ $rc -eq 2 ] && grep -q "point 0 (wheel.2.no_such_key=1).*wheel.2.no_such_key: unknown key" bad1.err && [ ! -e bad1 ]' "an unknown key: exit 2 naming the point and the key, nothing written"
"$NUTATE" sweep rw-static-imbalance --vary body.mass=2,-1 -o bad2 2> bad2.err; rc=$?
nt_check '[ $rc -eq 2 ] && grep -q "point 1 (body.mass=-1).*body.mass" bad2.err && [ ! -e bad2 ]' "a value the scenario refuses: exit 2 naming the point"
"$NUTATE" sweep rw-static-imbalance --vary body.mass=1:2 -o bad3 2> bad3.err
nt_check '[ $? -eq 2 ] && grep -q "LO:HI:N" bad3.err' "a range without N outside --lhs is refused"

"$NUTATE" sweep serial --jobs 1 --quiet; nt_check '[ $? -eq 0 ] && [ "$(ls serial/results/*.json | wc -l)" -eq 8 ]' "--jobs 1 runs every point"
plan -o par2; "$NUTATE" sweep par2 --jobs 2 --quiet
strip serial s1; strip par2 s2
nt_check 'diff -r s1 s2 > /dev/null' "--jobs 2 gives results byte-identical to --jobs 1 but the wall time"
plan -o gnu; parallel -j 2 < gnu/jobs.txt; strip gnu s3
nt_check 'diff -r s1 s3 > /dev/null' "parallel -j 2 < jobs.txt gives the same results"
plan -o tasks; for t in 0 1 2 3 4 5 6 7; do "$NUTATE" sweep tasks --task $t --quiet; done; strip tasks s4
nt_check 'diff -r s1 s4 > /dev/null' "--task I for each task gives the same results"

before=$(stat -c %Y.%s serial/results/00003.json)
"$NUTATE" sweep serial --jobs 2 2> rerun.err
nt_check '[ "$(stat -c %Y.%s serial/results/00003.json)" = "$before" ] && grep -q "0 done, 8 already done" rerun.err' "a re-run skips the points already done"

mv par2/points/00005.ini p5; rm par2/results/00005.json
"$NUTATE" sweep par2 --task 5 --quiet 2> f.err; rc=$?
nt_check '[ $rc -eq 2 ] && [ "$(json_field par2/results/00005.json status)" = failed ] && [ "$(json_field par2/results/00005.json exit_status)" = 2 ]' "a failed point records its status and exit status"
"$NUTATE" gather par2 -o t.csv 2> g.err; rc=$?
nt_check '[ $rc -eq 3 ] && grep -q "point 5" g.err && [ ! -e t.csv ]' "gather with a failed point: exit 3 naming it, no table"
rm par2/results/00006.json
"$NUTATE" gather par2 -o partial.csv --partial 2> gp.err
nt_check '[ $? -eq 0 ] && grep -q "^6,.*,missing," partial.csv && grep -q "^5,.*,failed,2," partial.csv' "--partial writes the table with the missing and failed points marked"
mv p5 par2/points/00005.ini; "$NUTATE" sweep par2 --jobs 2 --quiet; strip par2 s5
nt_check 'diff -r s1 s5 > /dev/null' "the failed and missing points run again on the next try"

"$NUTATE" gather serial -o table.csv; nt_check '[ $? -eq 0 ]' "gather writes the table"
python3 - table.csv << 'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 8, len(rows)
assert [r["index"] for r in rows] == [str(i) for i in range(8)]
assert rows[2]["wheel.*.speed_rpm"] == "3000" and rows[2]["wheel.*.static_imbalance"] == "3e-07"
for r in rows:
    assert r["status"] == "ok" and r["exit_status"] == "0"
    # the closed form is linear in the imbalance: 6.7e-7 over 3e-7 at the same speed
    for k in "xyz":
        float(r["sim_attitude_amp_" + k]); float(r["est_attitude_amp_" + k])
ratio = float(rows[1]["est_attitude_amp_z"]) / float(rows[0]["est_attitude_amp_z"])
assert abs(ratio - 6.7 / 3) < 1e-6, ratio
print("ok   the table reads back: 8 rows, values, estimates linear in the imbalance (ratio %.6f)" % ratio)
PY
[ $? -eq 0 ] || { echo "FAILED: the gathered table"; fail=1; }
"$NUTATE" gather serial --plot 'wheel.*.speed_rpm,attitude_amp_z,wheel.*.static_imbalance' -o fig.png
nt_check '[ $? -eq 0 ] && [ "$(python3 -c "import struct; d = open(\"fig.png\", \"rb\").read(24); print(d[:4] == b\"\\x89PNG\", struct.unpack(\">II\", d[16:24]))")" = "True (1600, 1000)" ]' "gather --plot draws the figure"
"$NUTATE" gather serial --plot 'wheel.*.speed_rpm,no_such_column' -o fig2.png 2> gc.err
nt_check '[ $? -eq 2 ] && grep -q "no_such_column" gc.err' "a plot of a column the table lacks is refused"
"$NUTATE" sweep rw-static-imbalance --vary 'wheel.*.speed_rpm=1000:6000' --log --vary 'control.k_q=0.001,0.002' \
    --lhs 6 --seed 7 --max-tasks 4 -o lhs --quiet
nt_check '[ $? -eq 0 ] && [ "$(json_field lhs/manifest.json point_count)" = 6 ] && [ "$(json_field lhs/manifest.json task_count)" = 3 ] && grep -q "^#SBATCH --array=0-2$" lhs/sweep.sbatch' "--lhs 6 --max-tasks 4: 6 points in 3 tasks of 2"
exit $fail
