#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# docs/reference/flags.md's tables against the program: the block between its flag-reference
# markers must be what `rotviz flag-reference` prints (rotviz/app/cli/reference.cpp), every flag
# of every command path with its value name, default and description.
#   flag_reference_test.sh ROTVIZ FLAGS_MD            check
#   flag_reference_test.sh ROTVIZ FLAGS_MD --update   rewrite the block from the program
set -euo pipefail
rotviz=$1 page=$2 mode=${3:-check}
fail() { echo "flag_reference_test: $*" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
begin='<!-- BEGIN flag-reference'
end='<!-- END flag-reference -->'
[[ $(grep -c "^$begin" "$page") -eq 1 && $(grep -cxF "$end" "$page") -eq 1 ]] \
  || fail "$page needs one line starting '$begin' and one line '$end'"
"$rotviz" flag-reference >"$tmp/generated.md" || fail "rotviz flag-reference failed"
awk -v b="$begin" -v e="$end" 'index($0, b) == 1 {inside = 1; next} $0 == e {inside = 0} inside' "$page" >"$tmp/checked_in.md"
if [[ $mode == --update ]]; then
  awk -v b="$begin" -v e="$end" -v gen="$tmp/generated.md" '
    index($0, b) == 1 {print; while ((getline line < gen) > 0) print line; skip = 1; next}
    $0 == e {skip = 0}
    !skip' "$page" >"$tmp/page.md"
  cat "$tmp/page.md" >"$page"
  echo "flag_reference_test: rewrote the flag tables of $page"
  exit 0
fi
if ! diff -u "$tmp/checked_in.md" "$tmp/generated.md" >"$tmp/diff"; then
  head -40 "$tmp/diff" >&2
  fail "$page is out of step with the program (above: - the page, + the program); regenerate it with
  bash tests/package/flag_reference_test.sh BUILD/app/rotviz $page --update"
fi
# The tables name every flag the help of every command path shows (a check of the generator).
# The command paths as --help lists them (golden check, …), each with its own section.
subcommands() { "$rotviz" "$@" --help | awk '/^Subcommands:/ {s = 1; next} s && !NF {exit} s {print $1}'; }
paths=()
for c in $(subcommands); do
  paths+=("$c")
  for s in $(subcommands "$c"); do paths+=("$c $s"); done
done
for path in "${paths[@]}"; do
  read -r -a words <<<"$path"
  help=$("$rotviz" "${words[@]}" --help)
  section=$(awk -v h="### \`rotviz $path\`" '$0 == h {s = 1; next} s && /^### / {exit} s' "$tmp/generated.md")
  [[ -n $section ]] || fail "the flag tables have no section for rotviz $path"
  for f in $(grep -o -- '--[a-z][a-z-]*' <<<"$help" | sort -u); do
    grep -qF -- "\`$f\`" <<<"$section" || fail "the flag table of rotviz $path lacks $f"
  done
done
echo "flag_reference_test: $page matches the program ($(grep -c '^| `-' "$tmp/generated.md") flag rows, ${#paths[@]} command paths)"
