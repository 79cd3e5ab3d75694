# nutate — helpers shared by the shell tests (tests/test_*.sh). Not a test itself (the build runs
# only test_*.sh). Source it with
#   . "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# The sourcing script keeps `fail` (0, set to 1 by any failed check) and exits with it.

# nt_workdir: W = a fresh directory under $TMPDIR (or /tmp), removed when the script exits, pass
# or fail; the script continues inside it.
nt_workdir() {
    W=$(mktemp -d)
    trap 'rm -rf "$W"' EXIT
    cd "$W"
}

# json_field FILE KEY: the top-level KEY of the JSON object in FILE ("null" for null).
json_field() {
    /usr/bin/python3 -c "import json, sys; v = json.load(open(sys.argv[1]))[sys.argv[2]]; print('null' if v is None else v)" "$1" "$2"
}

# compare_expect WANT_RC NAME ARGS...: `nutate compare ARGS --json` into NAME.json (stderr in
# NAME.err) must exit WANT_RC; otherwise FAILED and fail=1.
compare_expect() {
    local want=$1 name=$2; shift 2
    set +e; "$NUTATE" compare "$@" --json > "$name.json" 2> "$name.err"; local rc=$?; set -e
    if [ $rc -ne "$want" ]; then echo "FAILED: $name: exit $rc, want $want: $(cat "$name.err")"; fail=1; else echo "ok   $name: exit $rc"; fi
}

# nt_check CONDITION DESCRIPTION: evaluates CONDITION (a shell expression, in quotes); prints
# "ok   DESCRIPTION" or "FAILED: DESCRIPTION" and then sets fail=1.
nt_check() { if eval "$1"; then echo "ok   $2"; else echo "FAILED: $2"; fail=1; fi; }

# nt_run NAME COMMAND...: runs COMMAND with stdout in NAME.out and stderr in NAME.err; its exit
# status in $rc.
nt_run() { local name=$1; shift; "$@" > "$name.out" 2> "$name.err"; rc=$?; }
# ok WHAT / bad WHAT: one line of the report; bad also sets fail=1.
ok() { echo "ok   $1"; }
bad() { echo "FAILED: $1"; fail=1; }
