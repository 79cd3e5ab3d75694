#!/usr/bin/env bash
# Ctrl-C (SIGINT) and SIGTERM while an output is being written: the verb stops, removes its
# temporary file and exits 128 + N (130, 143), so nothing is left beside OUT or at OUT; and a
# full disk behind standard output is exit 3, not "done", and a pipe closed by its reader
# (`| head`) ends the verb quietly with 141 (docs/interface.md: never a crash or a signal;
# nothing left at OUT on failure). The signal is sent only once the temporary
# exists (polled), so the run is surely mid-write; no timing is asserted.
set -u
: "${NUTATE:?}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
ensure() { if ! eval "$1"; then echo "FAIL: $2"; fail=1; else echo "ok: $2"; fi; }

# Starts "$@" in $tmp/$name, waits (up to 60 s) for its temporary to appear, sends $sig,
# and leaves the exit status in $rc ($seen: 1 when the temporary was there when it was sent).
interrupt() {
    local name=$1 sig=$2
    shift 2
    mkdir -p "$tmp/$name"
    (cd "$tmp/$name" && exec "$NUTATE" "$@") &
    local pid=$! k
    seen=0
    for k in $(seq 600); do
        compgen -G "$tmp/$name/.*.tmp-*" >/dev/null && { seen=1; break; }
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.1
    done
    kill "-$sig" "$pid" 2>/dev/null
    wait "$pid"
    rc=$?
}

interrupt render INT render retrograde -o out.mp4 --width 64 --height 36 --fps 240 --duration 600 --quiet
ensure '[ "$seen" = 1 ]' "render: its temporary existed when SIGINT was sent"
ensure '[ "$rc" = 130 ]' "render + SIGINT exits 130 (got $rc)"
ensure '[ -z "$(ls -A "$tmp/render")" ]' "render + SIGINT leaves nothing: $(ls -A "$tmp/render" | tr '\n' ' ')"

interrupt simulate TERM simulate retrograde -o out.csv --rate 100000 --duration 500 --quiet --no-limits
ensure '[ "$seen" = 1 ]' "simulate: its temporary existed when SIGTERM was sent"
ensure '[ "$rc" = 143 ]' "simulate + SIGTERM exits 143 (got $rc)"
ensure '[ -z "$(ls -A "$tmp/simulate")" ]' "simulate + SIGTERM leaves nothing: $(ls -A "$tmp/simulate" | tr '\n' ' ')"

"$NUTATE" simulate retrograde -o - --rate 10 --duration 5 >/dev/full 2>"$tmp/full.err"
rc=$?
ensure '[ "$rc" = 3 ]' "simulate -o - onto a full disk exits 3 (got $rc)"
ensure 'grep -q "standard output" "$tmp/full.err"' "and says it was standard output"
"$NUTATE" presets >/dev/full 2>/dev/null
rc=$?
ensure '[ "$rc" = 3 ]' "presets onto a full disk exits 3 (got $rc)"
"$NUTATE" simulate retrograde -o - --rate 1000 --duration 100 2>"$tmp/pipe.err" | head -c 100 >/dev/null
rc=${PIPESTATUS[0]}
ensure '[ "$rc" = 141 ]' "simulate -o - into a pipe closed early exits 141 (128 + SIGPIPE, as the shell reports coreutils), not killed (got $rc)"
ensure '[ ! -s "$tmp/pipe.err" ]' "and quietly, like coreutils: $(head -c 200 "$tmp/pipe.err")"
"$NUTATE" presets 2>"$tmp/pipe2.err" | true
rc=${PIPESTATUS[0]}
ensure '[ "$rc" = 0 ] || [ "$rc" = 141 ]' "presets | true: 0 (written before the reader left) or 141 (got $rc)"
ensure '[ ! -s "$tmp/pipe2.err" ]' "and quietly: $(head -c 200 "$tmp/pipe2.err")"
exit $fail
