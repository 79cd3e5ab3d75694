#!/usr/bin/env bash
# Every signal does what docs/signals.md says:
# - SIGXFSZ (a write past `ulimit -f`) is ignored by nutate itself: the write fails, exit 3
#   with "File too large", and nothing is left, for every output kind (no `trap '' XFSZ` here:
#   that is the point);
# - SIGHUP, SIGQUIT, SIGALRM, SIGUSR1 and SIGUSR2 clean up as SIGINT and SIGTERM do: exit
#   128 + N, no temporary left (a SIGHUP the caller ignores, as nohup does, stays ignored);
# - a reader that closes its pipe early ends any output the same way: a quiet 141;
# - a missing $TMPDIR is named as such when an output to a device has to be staged there.
# Signals are sent once the temporary exists (polled), so the run is surely mid-write; no
# timing is asserted.
set -u
: "${NUTATE:?}"
. "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
fail=0
nt_workdir
small=(--width 64 --height 36 --fps 10 --duration 5 --quiet)

# 1. SIGXFSZ: 4 KiB of file size, every output kind.
xfsz() { # NAME ARGS...: runs in a fresh NAME/ under `ulimit -f 4`
    local name=$1
    shift
    mkdir "$name"
    (cd "$name" && ulimit -f 4 && exec "$NUTATE" "$@") 2> "$name.err"
    local rc=$?
    nt_check '[ $rc = 3 ]' "$name: a write past ulimit -f exits 3, not killed by SIGXFSZ (got $rc)"
    nt_check 'grep -q "File too large" "$name.err"' "$name: says \"File too large\": $(head -c 200 "$name.err")"
    nt_check '[ -z "$(ls -A "$name")" ]' "$name: nothing left: $(ls -A "$name" | tr '\n' ' ')"
}
xfsz mp4 render retrograde -o a.mp4 --width 160 --height 90 --fps 10 --duration 5 --quiet
xfsz webm render retrograde -o a.webm "${small[@]}"
xfsz gif render retrograde -o a.gif "${small[@]}"
xfsz pngseq render retrograde -o 'f_%03d.png' "${small[@]}"
xfsz csv simulate retrograde -o a.csv --duration 50
xfsz framemd5 render retrograde -o a.mp4 --framemd5 fm.txt --width 16 --height 16 --fps 60 --duration 60 --quiet
xfsz still still retrograde -o a.png --width 640 --height 360

# 2. The other signals that end a process: as SIGINT and SIGTERM.
interrupt() { # NAME SIG: a render with --framemd5 in NAME/, SIG once its temporary exists
    local name=$1 sig=$2 k
    mkdir "$name"
    (cd "$name" && exec "$NUTATE" render retrograde -o a.mp4 --framemd5 fm.txt --width 64 --height 36 --fps 240 \
        --duration 600 --quiet) 2> "$name.err" &
    local pid=$!
    seen=0
    for k in $(seq 600); do
        compgen -G "$name/.*.tmp-*" >/dev/null && { seen=1; break; }
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
    done
    kill "-$sig" "$pid" 2>/dev/null
    [ "$sig" = HUP ] && [ "${3:-}" = ignored ] && kill -TERM "$pid" 2>/dev/null
    wait "$pid"
    rc=$?
}
for sig in HUP QUIT ALRM USR1 USR2; do
    interrupt "sig$sig" "$sig"
    want=$((128 + $(kill -l "$sig")))
    nt_check '[ "$seen" = 1 ]' "SIG$sig: the temporary existed when it was sent"
    nt_check '[ "$rc" = "$want" ]' "SIG$sig: exit $want (got $rc)"
    nt_check '[ -z "$(ls -A "sig$sig")" ]' "SIG$sig: nothing left: $(ls -A "sig$sig" | tr '\n' ' ')"
    nt_check 'grep -q "interrupted" "sig$sig.err"' "SIG$sig: says it was interrupted: $(head -c 200 "sig$sig.err")"
done
# nohup: a SIGHUP ignored by the caller stays ignored; the SIGTERM that follows it ends the run.
trap '' HUP
interrupt nohup HUP ignored
trap - HUP
nt_check '[ "$rc" = 143 ]' "SIGHUP under nohup is ignored; the SIGTERM after it gives 143 (got $rc)"
nt_check '[ -z "$(ls -A nohup)" ]' "and nothing is left: $(ls -A nohup | tr '\n' ' ')"

# 3. One rule for a closed pipe: every output kind written into `| head -c 10` exits 141 quietly.
ln -s /dev/stdout out.mp4
ln -s /dev/stdout out.png
ln -s /dev/stdout out.svg
pipe() { # NAME ARGS...
    local name=$1
    shift
    "$NUTATE" "$@" 2> "pipe-$name.err" | head -c 10 > /dev/null
    local rc=${PIPESTATUS[0]}
    nt_check '[ $rc = 141 ]' "$name into a pipe closed early: 141 (got $rc)"
    nt_check '[ ! -s "pipe-$name.err" ]' "$name: quietly: $(head -c 200 "pipe-$name.err")"
}
pipe framemd5 render retrograde -o fm.mp4 --framemd5 /dev/stdout --width 16 --height 16 --fps 240 --duration 20 --quiet
pipe simulate simulate retrograde -o - --rate 1000 --duration 100
# (big enough, ~150 kB, that it cannot all fit in the 64 kB pipe buffer before head exits)
pipe mp4 render retrograde -o out.mp4 --width 160 --height 90 --fps 30 --duration 20 --quiet
pipe still still retrograde -o out.png --width 640 --height 360
pipe plot plot retrograde -o out.svg
nt_check '[ ! -e fm.mp4 ] && [ -z "$(compgen -G ".*.tmp-*")" ]' "the render that lost its --framemd5 reader left no video and no temporary"
nt_check '! grep -n "Broken pipe.*exit 3\|closed early) is exit 3" "$NUTATE_SOURCE_DIR/docs/output.md" "$NUTATE_SOURCE_DIR/docs/interface.md"' \
    "the docs give one rule for a closed pipe"

# 4. A missing $TMPDIR is named, not blamed on the output.
ln -s /dev/null devnull.mp4
mkfifo fifo.mp4
for out in devnull.mp4 fifo.mp4; do
    TMPDIR=/nonexistent "$NUTATE" render retrograde -o "$out" "${small[@]}" 2> "tmpdir-$out.err"
    rc=$?
    nt_check '[ $rc = 2 ]' "TMPDIR=/nonexistent, -o $out: exit 2 (got $rc)"
    nt_check 'grep -q "\$TMPDIR=/nonexistent: cannot make the staging file /nonexistent/nutate-stage-" "tmpdir-$out.err"' \
        "-o $out: the message names \$TMPDIR and the staging path: $(head -c 300 "tmpdir-$out.err")"
    nt_check '! grep -q "^nutate: $out: cannot write" "tmpdir-$out.err"' "-o $out: and does not blame the output"
done
exit $fail
