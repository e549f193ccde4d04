#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The generated man page and bash completion (rotviz/app/cli/cli_reference.hpp) against the program:
# groff reads the man page without a warning; every subcommand and every flag that `--help`
# shows is in the man page, and the completion offers each of them.
#   cli_reference_test.sh ROTVIZ MAN_PAGE.gz COMPLETION
set -euo pipefail
rotviz=$1 man=$2 completion=$3
fail() { echo "cli_reference_test: $*" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

gzip -dc "$man" >"$tmp/rotviz.1"
groff -k -man -Tutf8 -ww -z "$tmp/rotviz.1" 2>"$tmp/warnings" || fail "groff failed"
[[ ! -s $tmp/warnings ]] || fail "groff warns: $(head -3 "$tmp/warnings")"
text=$(groff -k -man -Tutf8 "$tmp/rotviz.1" | sed 's/\x1b\[[0-9;]*m//g; s/.\x08//g')

# The subcommands and their flags, as --help lists them (CLI11: "Subcommands:" then a name a line).
mapfile -t commands < <("$rotviz" --help | awk '/^Subcommands:/ {s = 1; next} s && !NF {exit} s {print $1}')
[[ ${#commands[@]} -ge 4 ]] || fail "rotviz --help lists ${#commands[@]} subcommands"
# shellcheck disable=SC1090
source "$completion"
complete_words() {  # the completions bash offers for the words "$@", the last one being completed
  COMP_WORDS=(rotviz "$@")
  COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))
  COMPREPLY=()
  _rotviz
  printf '%s\n' "${COMPREPLY[@]}"
}
for c in "${commands[@]}"; do
  grep -q "rotviz $c" <<<"$text" || fail "the man page has no section for $c"
  complete_words "${c:0:3}" | grep -qx "$c" || fail "completing ${c:0:3} does not offer $c"
  mapfile -t flags < <("$rotviz" "$c" --help | grep -o -- '--[a-z][a-z-]*' | sort -u)
  offered=$(complete_words "$c" --)
  for f in "${flags[@]}"; do
    grep -qF -- "$f" <<<"$text" || fail "the man page lacks $c $f"
    grep -qx -- "$f" <<<"$offered" || fail "the completion of $c lacks $f"
  done
  # The help is read whole first: grep -q stops at its first match, and rotviz writing the rest
  # would then die of SIGPIPE, which pipefail reports as a failure.
  help=$("$rotviz" "$c" --help)
  grep -q '^Examples:' <<<"$help" || [[ $c == completion ]] || fail "$c --help shows no examples"
done
# A flag completes from its prefix, and a flag's value completes as a file name.
complete_words render --wid | grep -qx -- --width || fail "render --wid does not complete to --width"
touch "$tmp/scene_for_completion.toml"
complete_words animate -o "$tmp/scene_for" | grep -qx "$tmp/scene_for_completion.toml" || fail "animate -o does not complete file names"
echo "cli_reference_test: ${#commands[@]} commands, their flags in the man page and the completion"
