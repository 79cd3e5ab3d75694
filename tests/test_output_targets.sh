#!/usr/bin/env bash
# What an output path is decides how it is written (docs/output.md): a character device, FIFO or
# /dev/stdout is written in place (never replaced by a regular file); a symbolic link is written
# through to its target, which is replaced atomically while the link stays; a directory, block
# device or socket is refused with exit 2 before any work; two outputs (or an output and an
# input) of one command that are one file are a usage error; a frame pattern must end in .png;
# a failed write to standard output is exit 3 for --help as for everything else.
# The real /dev/null is never written by this test: a mknod'd copy (root only) stands in for it,
# and at the end /dev/null must still be a character device (what the bug destroyed).
set -u
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0
small=(--width 64 --height 36 --fps 10 --duration 1 --quiet)

"$NUTATE" simulate retrograde -o ref.csv --duration 1 --quiet
"$NUTATE" still direct -o ref.png --width 64 --height 36 --quiet

# --- character devices (a private null device: 1,3) ---------------------------------------
if [ "$(id -u)" = 0 ] && mknod null.csv c 1 3 2>/dev/null; then
  for f in null.gif null.png null.svg null.md5; do mknod "$f" c 1 3; done
  nt_run sim "$NUTATE" simulate retrograde -o null.csv --duration 1 --quiet
  nt_check '[ $rc = 0 ] && [ -c null.csv ]' "simulate -o CHAR-DEVICE exits 0 and the device stays a device (rc $rc)"
  nt_run gif "$NUTATE" render direct -o null.gif "${small[@]}" --framemd5 null.md5
  nt_check '[ $rc = 0 ] && [ -c null.gif ] && [ -c null.md5 ]' "render -o DEVICE.gif --framemd5 DEVICE: both stay devices (rc $rc)"
  nt_run png "$NUTATE" still direct -o null.png --width 64 --height 36 --quiet
  nt_check '[ $rc = 0 ] && [ -c null.png ]' "still -o DEVICE.png stays a device (rc $rc)"
  nt_run svg "$NUTATE" plot retrograde -o null.svg --quiet
  nt_check '[ $rc = 0 ] && [ -c null.svg ]' "plot -o DEVICE.svg stays a device (rc $rc)"
  nt_check '[ -z "$(ls -A | grep "\.tmp-")" ]' "no temporary left beside the devices"
  mknod blk.csv b 7 200
  nt_run blk "$NUTATE" simulate retrograde -o blk.csv --duration 1
  nt_check '[ $rc = 2 ] && grep -q "block device" blk.err && [ -b blk.csv ]' "a block device is refused with exit 2 (rc $rc: $(cat blk.err))"
else
  echo "skip character/block device checks (not root)"
fi

# --- FIFOs: the reader gets the bytes a regular file would hold -----------------------------
mkfifo fifo.csv fifo.png
cat fifo.csv > got.csv & reader=$!
nt_run fifo "$NUTATE" simulate retrograde -o fifo.csv --duration 1 --quiet
wait $reader
nt_check '[ $rc = 0 ] && [ -p fifo.csv ] && cmp -s got.csv ref.csv' "simulate -o FIFO: rc $rc, still a FIFO, the reader got the CSV"
cat fifo.png > got.png & reader=$!
nt_run fifop "$NUTATE" still direct -o fifo.png --width 64 --height 36 --quiet
wait $reader
nt_check '[ $rc = 0 ] && [ -p fifo.png ] && cmp -s got.png ref.png' "still -o FIFO.png: rc $rc, still a FIFO, the reader got the PNG"

# A FIFO nobody reads: opening it waits for a reader, and Ctrl-C still ends the wait (exit 130).
# (timeout only guards against a hang; no time is asserted.)
mkfifo lonely.csv
timeout -s KILL 60 "$NUTATE" simulate retrograde -o lonely.csv --duration 1 --quiet 2> lonely.err & pid=$!
sleep 0.3
kill -INT $pid; wait $pid; rc=$?
nt_check '[ $rc = 130 ] && [ -p lonely.csv ]' "a FIFO with no reader: SIGINT ends the wait, exit 130 (rc $rc)"

# --- /dev/stdout: the shell's descriptor, appended to when it was opened with >> --------------
echo "# kept" > app.csv
"$NUTATE" simulate retrograde -o /dev/stdout --duration 1 --quiet >> app.csv; rc=$?
nt_check '[ $rc = 0 ] && [ "$(head -1 app.csv)" = "# kept" ] && [ "$(tail -n +2 app.csv | md5sum)" = "$(md5sum < ref.csv)" ]' \
  "simulate -o /dev/stdout >> FILE appends the CSV (rc $rc)"

# --- symbolic links: written through; the link stays a link --------------------------------
echo old > real.csv
ln -s real.csv link.csv
nt_run link "$NUTATE" simulate retrograde -o link.csv --duration 1 --quiet
nt_check '[ $rc = 0 ] && [ -L link.csv ] && [ "$(readlink link.csv)" = real.csv ] && cmp -s real.csv ref.csv' \
  "simulate -o LINK replaces the link's target, keeps the link (rc $rc)"
mkdir sub
ln -s sub/new.png dangling.png
nt_run dang "$NUTATE" still direct -o dangling.png --width 64 --height 36 --quiet
nt_check '[ $rc = 0 ] && [ -L dangling.png ] && cmp -s sub/new.png ref.png' "still -o DANGLING-LINK creates the target (rc $rc)"
ln -s link.csv chain.csv
nt_run chain "$NUTATE" simulate retrograde -o chain.csv --duration 1 --quiet
nt_check '[ $rc = 0 ] && [ -L chain.csv ] && [ -L link.csv ] && [ -f real.csv ] && [ -z "$(ls -A sub | grep tmp)" ]' "a chain of links is followed to its end (rc $rc)"

# --- refused before any work: directories, sockets ------------------------------------------
mkdir dir.mp4 dir.png dir.svg dir.md5 dir.csv
nt_run dot "$NUTATE" simulate retrograde -o . --quiet
nt_check '[ $rc = 2 ] && grep -q "is a directory" dot.err' "simulate -o . exits 2 like other directories (rc $rc)"
nt_run dcsv "$NUTATE" simulate retrograde -o dir.csv --quiet
nt_check '[ $rc = 2 ] && grep -q "is a directory" dcsv.err' "simulate -o DIR exits 2 (rc $rc)"
nt_run slash "$NUTATE" simulate retrograde -o new.csv/ --quiet
nt_check '[ $rc = 2 ] && [ ! -e new.csv ]' "simulate -o NAME/ exits 2 (rc $rc)"
nt_run dmp4 "$NUTATE" render direct -o dir.mp4 "${small[@]}"
nt_check '[ $rc = 2 ] && grep -q "is a directory" dmp4.err' "render -o DIR.mp4 exits 2 (rc $rc)"
nt_run dmd5 "$NUTATE" render direct -o v.mp4 --framemd5 dir.md5 "${small[@]}"
nt_check '[ $rc = 2 ] && [ ! -e v.mp4 ] && grep -q "is a directory" dmd5.err' "render --framemd5 DIR exits 2, no video left (rc $rc)"
nt_run dpng "$NUTATE" still direct -o dir.png --quiet
nt_check '[ $rc = 2 ] && grep -q "is a directory" dpng.err' "still -o DIR.png exits 2 (rc $rc)"
nt_run dsvg "$NUTATE" plot retrograde -o dir.svg --quiet
nt_check '[ $rc = 2 ] && grep -q "is a directory" dsvg.err' "plot -o DIR.svg exits 2 (rc $rc)"
nt_run ddiff "$NUTATE" compare ref.png ref.png --diff dir.png
nt_check '[ $rc = 2 ] && grep -q "is a directory" ddiff.err' "compare --diff DIR exits 2 (rc $rc)"
nt_run nodir "$NUTATE" render direct -o 'missing/f_%02d.png' "${small[@]}"
nt_check '[ $rc = 2 ] && [ ! -e missing ]' "render into a missing directory exits 2 (rc $rc)"
/usr/bin/python3 -c 'import socket; s = socket.socket(socket.AF_UNIX); s.bind("sock.csv")'
nt_run sock "$NUTATE" simulate retrograde -o sock.csv --duration 1
nt_check '[ $rc = 2 ] && grep -q "socket" sock.err && [ -S sock.csv ]' "a socket is refused with exit 2 (rc $rc)"

# --- two outputs (or an output and an input) that are one file -------------------------------
nt_run same "$NUTATE" render direct -o x.mp4 --framemd5 x.mp4 "${small[@]}"
nt_check '[ $rc = 2 ] && grep -q "same file" same.err && [ ! -e x.mp4 ]' "render -o x.mp4 --framemd5 x.mp4 exits 2 (rc $rc)"
nt_run same2 "$NUTATE" render direct -o x.mp4 --framemd5 ./sub/../x.mp4 "${small[@]}"
nt_check '[ $rc = 2 ] && grep -q "same file" same2.err' "... also spelt ./sub/../x.mp4 (rc $rc)"
echo keep > y.mp4; ln y.mp4 hard.md5; ln -s y.mp4 soft.md5
nt_run hard "$NUTATE" render direct -o y.mp4 --framemd5 hard.md5 "${small[@]}"
nt_check '[ $rc = 2 ] && grep -q "same file" hard.err && [ "$(cat y.mp4)" = keep ]' "... or a hard link of it (rc $rc)"
nt_run soft "$NUTATE" render direct -o y.mp4 --framemd5 soft.md5 "${small[@]}"
nt_check '[ $rc = 2 ] && grep -q "same file" soft.err && [ "$(cat y.mp4)" = keep ]' "... or a symbolic link to it (rc $rc)"
nt_run seqmd5 "$NUTATE" render direct -o 'sq_%02d.png' --framemd5 ./sq_03.png "${small[@]}"
nt_check '[ $rc = 2 ] && grep -q "one of the frames" seqmd5.err && [ ! -e sq_03.png ]' "--framemd5 onto a frame of the PNG sequence exits 2 (rc $rc)"
cp ref.png a.png; cp ref.png b.png
nt_run cmpsame "$NUTATE" compare a.png b.png --diff b.png
nt_check '[ $rc = 2 ] && grep -q "same file" cmpsame.err && cmp -s b.png ref.png' "compare --diff ACTUAL exits 2, the input untouched (rc $rc)"

# --- frame patterns end in .png ---------------------------------------------------------------
mkdir pat; cd pat
nt_run pmp4 "$NUTATE" render direct -o '%d.mp4' "${small[@]}"
nt_check '[ $rc = 2 ] && [ "$(ls -A | grep -v "\.err$\|\.out$")" = "" ]' "render -o %d.mp4 exits 2 and writes nothing (rc $rc)"
nt_run pjpg "$NUTATE" render direct -o 'x_%04d.jpg' "${small[@]}"
nt_check '[ $rc = 2 ] && grep -q "ending in .png" pjpg.err && [ "$(ls -A | grep -v "\.err$\|\.out$")" = "" ]' "render -o x_%04d.jpg exits 2 and writes nothing (rc $rc)"
nt_run pdir "$NUTATE" render direct -o 'f_%02d/a.png' "${small[@]}"
nt_check '[ $rc = 2 ]' "a pattern in the directory part exits 2 (rc $rc)"
cd ..

# --- a failed write to standard output is exit 3, --help included ------------------------------
"$NUTATE" --help > /dev/full 2>/dev/null; rc=$?
nt_check '[ $rc = 3 ]' "--help > /dev/full exits 3 (rc $rc)"
"$NUTATE" render --help > /dev/full 2>/dev/null; rc=$?
nt_check '[ $rc = 3 ]' "render --help > /dev/full exits 3 (rc $rc)"
"$NUTATE" --version > /dev/full 2>/dev/null; rc=$?
nt_check '[ $rc = 3 ]' "--version > /dev/full exits 3 (rc $rc)"

# --- options that do not apply to the format: a warning, the output still made ---------------
nt_run pre "$NUTATE" render direct -o p.webm --preset slow "${small[@]}"
nt_check '[ $rc = 0 ] && grep -q "warning: --preset" pre.err && [ -s p.webm ]' "--preset with WebM warns (rc $rc)"
nt_run crf "$NUTATE" render direct -o p.gif --crf 20 "${small[@]}"
nt_check '[ $rc = 0 ] && grep -q "warning: --crf" crf.err && [ -s p.gif ]' "--crf with GIF warns (rc $rc)"
nt_run crfm "$NUTATE" render direct -o p.mp4 --crf 20 --preset fast "${small[@]}"
nt_check '[ $rc = 0 ] && ! grep -q warning crfm.err' "--crf and --preset with MP4: no warning (rc $rc)"

nt_check '[ -c /dev/null ]' "/dev/null is still a character device"
exit $fail
