#!/usr/bin/env bash
# The bash completion (scripts/nutate-completion.bash) offers what the command accepts: it reads
# verbs, options, presets and --set keys from the command's own output, so this test runs the
# completion function as bash would and checks the answers against known members of each list
# — if a help text or a message it reads changes shape, this fails.
set -uo pipefail
: "${NUTATE:?}" "${NUTATE_SOURCE_DIR:?}"
. "$NUTATE_SOURCE_DIR/scripts/nutate-completion.bash"
fail=0
# complete WORDS...: the completions for the last word, one a line.
complete_words() {
    COMP_WORDS=("$NUTATE" "$@")
    COMP_CWORD=$#
    _nutate
    printf '%s\n' "${COMPREPLY[@]}"
}
want() { # want NAME EXPECTED WORDS...
    local name=$1 expected=$2; shift 2
    local got
    got=$(complete_words "$@" | tr '\n' ' ')
    if [[ " $got " == *" $expected "* ]]; then echo "ok   $name: $expected"; else echo "FAILED: $name: want $expected in: $got"; fail=1; fi
}
want "verbs" simulate ""
want "verbs by prefix" plot pl
want "help VERB" render help re
want "options of render" --framemd5 render --fr
want "options of simulate" --rate simulate --ra
want "the export verb" export ex
want "options of export" --tolerance export --to
want "options end with --" -- info --
want "presets" dzhanibekov render dz
want "--set sections" body. info --set ""
want "--set wheel section" wheel.1. info --set wh
want "--set keys" body.mass= info --set body.m
want "--set wheel keys" wheel.1.static_imbalance= info --set wheel.1.st
want "verbs: sweep" sweep sw
want "options of sweep" --vary sweep --va
want "sweep --render" still sweep --render st
want "options of gather" --partial gather --pa
want "options of render: --chunk" --chunk render --chu
want "options of concat" --quiet concat --qu
exit $fail
