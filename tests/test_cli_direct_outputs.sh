#!/usr/bin/env bash
# Outputs that must not be replaced by the temporary-then-rename (docs/interface.md: "OUT that is
# a character device or a FIFO is written directly, never replaced"; src/core/atomic_file.c):
# a FIFO, a link into /proc/self/fd (what /dev/stdout is), and a symbolic link to a file (which
# stays a link while the file it names is replaced). All inside a temporary directory: the
# test never names /dev/stdout itself, which a regression would replace when run as root.
set -uo pipefail
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
nt_workdir
fail=0

mkfifo fifo.csv
timeout 60 cat fifo.csv > from_fifo.csv &
"$NUTATE" simulate retrograde --rate 10 --duration 1 -o fifo.csv 2> fifo.err; rc=$?
wait
[ $rc -eq 0 ] && [ -p fifo.csv ] && [ "$(wc -l < from_fifo.csv)" -eq 12 ] \
    && ok "simulate into a FIFO: written through it (12 lines), the FIFO kept" || bad "FIFO: exit $rc, $(cat fifo.err)"

mkfifo fifo2.csv
timeout 60 head -c 10 fifo2.csv > /dev/null &
"$NUTATE" simulate retrograde --rate 1000 --duration 100 -o fifo2.csv 2> fifo2.err; rc=$?
wait
[ $rc -eq 141 ] && [ -p fifo2.csv ] && [ ! -s fifo2.err ] \
    && ok "a FIFO whose reader leaves: exit 141, quietly, the FIFO kept" || bad "FIFO closed early: exit $rc, $(cat fifo2.err), $(ls -l fifo2.csv)"

mkfifo fifo.png
timeout 60 cat fifo.png > from_fifo.png &
"$NUTATE" still retrograde --width 64 --height 48 -o fifo.png 2> still.err; rc=$?
wait
[ $rc -eq 0 ] && [ -p fifo.png ] && /usr/bin/python3 -c "import sys; from PIL import Image; assert Image.open(sys.argv[1]).size == (64, 48)" from_fifo.png \
    && ok "still into a FIFO: a 64x48 PNG came through, the FIFO kept" || bad "still into a FIFO: exit $rc, $(cat still.err)"

ln -s /proc/self/fd/1 stdout
"$NUTATE" simulate retrograde --rate 10 --duration 1 -o stdout > redirected.csv 2> link.err; rc=$?
[ $rc -eq 0 ] && [ -L stdout ] && [ "$(wc -l < redirected.csv)" -eq 12 ] \
    && ok "a link to /proc/self/fd/1 (as /dev/stdout is): written through, the link kept" || bad "stdout link: exit $rc, $(cat link.err)"

ln -s real.csv link.csv
"$NUTATE" simulate retrograde --rate 10 --duration 1 -o link.csv 2> sym.err; rc=$?
[ $rc -eq 0 ] && [ -L link.csv ] && [ "$(wc -l < real.csv)" -eq 12 ] && [ -z "$(ls -A | grep tmp)" ] \
    && ok "a symlink to a file: the file it names written, the link kept, no temporary left" || bad "symlink: exit $rc, $(cat sym.err); $(ls -la)"
exit $fail
