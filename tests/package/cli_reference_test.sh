#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The generated man pages and completions (rotviz/app/cli/reference.hpp) against the program:
# rotviz(1) and one page a subcommand, each read by groff without a warning, with EXIT STATUS and
# ENVIRONMENT, and every flag that the subcommand's --help shows; --help shows value names, not
# CLI11's type labels; the bash, zsh and fish scripts parse, and each offers every subcommand
# (golden check too), every flag, and an enumerated flag's values, each of which the program
# accepts.
#   cli_reference_test.sh ROTVIZ MAN_DIR BASH_COMPLETION ZSH_COMPLETION FISH_COMPLETION
set -euo pipefail
rotviz=$1 man_dir=$2 bash_completion=$3 zsh_completion=$4 fish_completion=$5
fail() { echo "cli_reference_test: $*" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

man_text() {  # a page as groff shows it, after checking that groff reads it without a warning
  gzip -dc "$man_dir/$1.1.gz" >"$tmp/$1.1"
  groff -k -man -Tutf8 -ww -z "$tmp/$1.1" 2>"$tmp/warnings" || fail "groff failed on $1(1)"
  [[ ! -s $tmp/warnings ]] || fail "groff warns on $1(1): $(head -3 "$tmp/warnings")"
  groff -k -man -Tutf8 "$tmp/$1.1" 2>/dev/null | sed 's/\x1b\[[0-9;]*m//g; s/.\x08//g'
}
has_sections() {  # PAGE TEXT: the sections every page has
  for section in NAME SYNOPSIS OPTIONS 'EXIT STATUS' ENVIRONMENT 'SEE ALSO'; do
    grep -q "^$section" <<<"$2" || fail "$1(1) has no $section"
  done
  grep -q 'ROTVIZ_MAX_PIXELS' <<<"$2" || fail "$1(1)'s ENVIRONMENT lacks ROTVIZ_MAX_PIXELS"
}

# The subcommands, as --help lists them (CLI11: "Subcommands:" then a name a line), and their
# own subcommands (golden check, ...): the command paths.
subcommands() { "$rotviz" "$@" --help | awk '/^Subcommands:/ {s = 1; next} s && !NF {exit} s {print $1}'; }
mapfile -t commands < <(subcommands)
[[ ${#commands[@]} -ge 4 ]] || fail "rotviz --help lists ${#commands[@]} subcommands"
root_text=$(man_text rotviz)
has_sections rotviz "$root_text"
pages=$(cd "$man_dir" && ls | sort | tr '\n' ' ')
expected=$(printf '%s\n' rotviz.1.gz "${commands[@]/#/rotviz-}" | sed '2,$ s/$/.1.gz/' | sort | tr '\n' ' ')
[[ $pages == "$expected" ]] || fail "the man pages are $pages; the commands want $expected"
paths=()
for c in "${commands[@]}"; do
  paths+=("$c")
  mapfile -t subs < <(subcommands "$c")
  for s in "${subs[@]}"; do paths+=("$c $s"); done
done

# shellcheck disable=SC1090
source "$bash_completion"
bash_complete() {  # the completions bash offers for the words "$@", the last one being completed
  COMP_WORDS=(rotviz "$@")
  COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))
  COMPREPLY=()
  _rotviz
  printf '%s\n' "${COMPREPLY[@]}"
}
zsh -n "$zsh_completion" || fail "zsh cannot parse $zsh_completion"
zsh_complete() {  # the same in zsh: compadd and _files stubbed, words and CURRENT as zsh sets them
  # shellcheck disable=SC2016
  zsh -f -c 'compdef() { :; }; compadd() { [[ $1 == -- ]] && shift; print -l -- "$@"; }; _files() { print -- "<files>"; }
             source "$1"; shift; words=(rotviz "$@"); CURRENT=$#words; _rotviz' zsh "$zsh_completion" "$@"
}
fish -n "$fish_completion" || fail "fish cannot parse $fish_completion"
fish_complete() {  # fish's own answer for the command line "rotviz $*"
  fish --no-config -c 'source $argv[1]; complete -C "rotviz $argv[2]"' "$fish_completion" "$*" | cut -f1
}
all_shells() {  # EXPECTED WORD...: every shell offers EXPECTED for the words
  local want=$1; shift
  bash_complete "$@" | grep -xF -- "$want" >/dev/null || fail "bash: completing '$*' does not offer $want"
  zsh_complete "$@" | grep -xF -- "$want" >/dev/null || fail "zsh: completing '$*' does not offer $want"
  fish_complete "$@" | grep -xF -- "$want" >/dev/null || fail "fish: completing '$*' does not offer $want"
}

for path in "${paths[@]}"; do
  read -r -a words <<<"$path"
  page=rotviz-${words[0]}
  text=$(man_text "$page")
  has_sections "$page" "$text"
  grep -q "rotviz-${words[0]}(1)" <<<"$root_text" || fail "rotviz(1) does not name $page(1)"
  # The help is read whole first: grep -q stops at its first match, and rotviz writing the rest
  # would then die of SIGPIPE, which pipefail reports as a failure.
  help=$("$rotviz" "${words[@]}" --help)
  grep -q '^Examples:' <<<"$help" || [[ $path == completion || ${#words[@]} -gt 1 ]] || fail "$path --help shows no examples"
  ! grep -nE -- '-[a-z] [A-Z]*(INT|FLOAT|TEXT|NUMBER|UINT)\b|:(INT|FLOAT|NUMBER|TEXT|POSITIVE|FILE)\b' <<<"$help" \
    || fail "$path --help shows CLI11's type labels"
  partial=${words[-1]:0:3}
  all_shells "${words[-1]}" "${words[@]:0:${#words[@]}-1}" "$partial"
  mapfile -t flags < <(grep -o -- '--[a-z][a-z-]*' <<<"$help" | sort -u)
  bash_flags=$(bash_complete "${words[@]}" --)
  zsh_flags=$(zsh_complete "${words[@]}" --)
  fish_flags=$(fish_complete "${words[@]}" --)
  for f in "${flags[@]}"; do
    grep -qF -- "$f" <<<"$text" || fail "$page(1) lacks $path $f"
    for shell in bash zsh fish; do
      offered=${shell}_flags
      grep -qx -- "$f" <<<"${!offered}" || fail "the $shell completion of $path lacks $f"
    done
  done
  # An enumerated flag ("--theme light|dark" in --help): each shell offers its values, and the
  # program takes each of them.
  while read -r flag values; do
    for v in ${values//|/ }; do
      all_shells "$v" "${words[@]}" "$flag" ""
      case $path in
        render) run=(render --width 32 --height 18 "$flag" "$v" -o "$tmp/figure") && [[ $flag == --format ]] || run+=(--format png) ;;
        animate) run=(animate --width 32 --height 18 --frames-count 2 "$flag" "$v" -o "$tmp/frames") ;;
        completion) run=(completion "$v") ;;
        *) continue ;;
      esac
      [[ $flag == --shard-layout ]] && run+=(--shard 0/1)
      rm -rf "$tmp/figure" "$tmp/frames" "$tmp/figure.tex"
      "$rotviz" "${run[@]}" -q >/dev/null 2>"$tmp/err" || fail "rotviz ${run[*]} fails: $(cat "$tmp/err")"
    done
  done < <(grep -oE -- '--[a-z-]+ [a-z0-9_-]+(\|[a-z0-9_-]+)+' <<<"$help" | sort -u)
done
# The SHELL of completion is a positional with values.
all_shells zsh completion ""
# A flag completes from its prefix, and a flag's value completes as a file name.
all_shells --width render --wid
bash_complete golden check --max- | grep -x -- --max-delta >/dev/null || fail "golden check --max- does not complete to --max-delta"
touch "$tmp/scene_for_completion.toml"
bash_complete animate -o "$tmp/scene_for" | grep -x "$tmp/scene_for_completion.toml" >/dev/null || fail "bash: animate -o does not complete file names"
zsh_complete animate -o "$tmp/scene_for" | grep -x '<files>' >/dev/null || fail "zsh: animate -o does not complete file names"
fish_complete animate -o "$tmp/scene_for" | grep -x "$tmp/scene_for_completion.toml" >/dev/null || fail "fish: animate -o does not complete file names"
echo "cli_reference_test: ${#paths[@]} command paths, their man pages, flags and values in three shells' completions"
