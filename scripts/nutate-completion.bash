# bash completion for nutate (installed as share/bash-completion/completions/nutate).
#
# Everything it offers comes from the command itself, so it cannot drift from it: the verbs from
# `nutate --help`, each verb's options from `nutate VERB --help`, the presets from
# `nutate presets`, and the scenario sections and keys for --set from the messages nutate gives
# for an unknown one (tests/test_completion.sh checks all four against the command).

_nutate_cmd() { "${_nutate_exe:-nutate}" "$@" 2>&1; }

_nutate_verbs() {
    _nutate_cmd --help | sed -n 's/^  nutate \([a-z]*\) .*/\1/p' | grep -v '^help$'
    echo help
}

_nutate_options() {
    _nutate_cmd "$1" --help | grep -oE -- '(^|[ ,])--?[a-z][a-z0-9-]*' | tr -d ' ,' | sort -u
    echo --
}

_nutate_presets() { _nutate_cmd presets | awk '{ print $1 }'; }

# --set SECTION.KEY=VALUE: sections, then the keys of one (wheel.N as wheel.1 ...).
_nutate_set_words() {
    local cur=$1
    if [[ $cur != *.* || $cur =~ ^wheel\.[0-9]+$ ]]; then
        local s
        for s in $(_nutate_cmd info --set nt-no-such.x=1 | sed -n 's/.*unknown section (known: \(.*\))$/\1/p' | tr -d ','); do
            [[ $s == wheel.N ]] && s=wheel.1
            echo "$s."
        done
        return
    fi
    local section=${cur%.*}
    local k
    for k in $(_nutate_cmd info --set "$section.nt-no-such=1" | sed -n 's/.*(known in \[[^]]*\]: \(.*\))$/\1/p' | tr -d ','); do
        echo "$section.$k="
    done
}

_nutate() {
    local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}
    local _nutate_exe=${COMP_WORDS[0]}
    COMPREPLY=()
    if [ "$COMP_CWORD" -eq 1 ]; then
        mapfile -t COMPREPLY < <(compgen -W "$(_nutate_verbs) --help --version" -- "$cur")
        return
    fi
    local verb=${COMP_WORDS[1]}
    if [ "$verb" = help ]; then
        [ "$COMP_CWORD" -eq 2 ] && mapfile -t COMPREPLY < <(compgen -W "$(_nutate_verbs)" -- "$cur")
        return
    fi
    case $prev in
        -o|--output|--diff|--framemd5)
            compopt -o filenames 2> /dev/null
            mapfile -t COMPREPLY < <(compgen -f -- "$cur")
            return;;
        --theme)
            mapfile -t COMPREPLY < <(compgen -W "dark light" -- "$cur")
            return;;
        --shaders)
            compopt -o filenames 2> /dev/null
            mapfile -t COMPREPLY < <(compgen -d -- "$cur")
            return;;
        --set)
            compopt -o nospace 2> /dev/null
            mapfile -t COMPREPLY < <(compgen -W "$(_nutate_set_words "$cur")" -- "$cur")
            return;;
        -t|--time|--width|--height|--fps|--duration|--rate|--crf|--preset|--msaa|--panels|--title|\
        --max-diff|--max-bad-pixels|--max-rmse|--min-psnr|--min-ssim|--pixel-threshold|\
        --vary|--lhs|--seed|--max-tasks|--task|--jobs|--plot|--frames|--chunk)
            return;;
        --render)
            mapfile -t COMPREPLY < <(compgen -W "still video" -- "$cur")
            return;;
    esac
    local w after_dashdash=0
    for w in "${COMP_WORDS[@]:2:COMP_CWORD-2}"; do [ "$w" = -- ] && after_dashdash=1; done
    if [[ $cur == -* && $after_dashdash -eq 0 ]]; then
        mapfile -t COMPREPLY < <(compgen -W "$(_nutate_options "$verb")" -- "$cur")
        return
    fi
    compopt -o filenames 2> /dev/null
    case $verb in
        compare|concat) mapfile -t COMPREPLY < <(compgen -f -- "$cur");;
        presets|palette) ;;
        *) mapfile -t COMPREPLY < <(compgen -W "$(_nutate_presets)" -- "$cur"; compgen -f -X '!*.ini' -- "$cur"; compgen -d -- "$cur");;
    esac
}
complete -F _nutate nutate
