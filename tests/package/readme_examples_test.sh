#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The examples of README.md and of every docs/**/*.md, run as written against an install: installs
# BUILD_DIR into a temporary prefix, puts its bin/ first on PATH and, for each page, copies its
# share/rotviz/assets into an empty folder (as the README tells an installed user to) and runs
# there, in page order, every ```sh block that calls rotviz, each as one `bash -e -o pipefail`
# script. A page is self-contained: its blocks may use what its earlier blocks wrote, never
# another page's. Blocks that do not call rotviz (the
# set-up, the developers' scripts) are not examples of the program and are left out. The one
# marker, an HTML comment on the line right above the opening fence, skips a block:
#     <!-- readme-test: skip (needs a cluster) -->
# for what cannot run on one machine (Slurm); the reason in parentheses is printed. An example
# that is meant to fail belongs in a plain ``` block (a transcript), which is never run.
#   readme_examples_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
export PATH=$tmp/prefix/bin:$PATH
pages=(README.md)
while IFS= read -r page; do pages+=("$page"); done < <(cd "$src" && find docs -name '*.md' | LC_ALL=C sort)

# Split each page into blocks: blocks/PPP/NNN.sh (with the page and line in its first comment)
# and blocks/PPP/NNN.skip holding the reason of a skip marker.
for i in "${!pages[@]}"; do
  dir=$tmp/blocks/$(printf %03d "$i")
  mkdir -p "$dir"
  awk -v dir="$dir" -v page="${pages[$i]}" '
  /^```sh[[:space:]]*$/ && !inside {
    inside = 1; n++; file = sprintf("%s/%03d.sh", dir, n)
    printf "# %s line %d\n", page, NR > file
    if (prev ~ /^<!-- readme-test: skip/) { reason = prev; sub(/^<!-- readme-test: skip */, "", reason); sub(/ *-->.*/, "", reason); print reason > sprintf("%s/%03d.skip", dir, n) }
    next
  }
  /^```/ && inside { inside = 0; close(file); next }
  inside { print > file }
  { prev = $0 }' "$src/${pages[$i]}"
done

ran=0 skipped=0 failed=0
calls_rotviz='(^|[][:space:];|&(`$"'"'"'])rotviz([[:space:]]|$)'  # rotviz as a command word, also quoted
for block in "$tmp"/blocks/*/*.sh; do
  work=$tmp/work/$(basename "$(dirname "$block")")  # one fresh folder a page
  if [[ ! -d $work ]]; then mkdir -p "$work" && cp -r "$tmp/prefix/share/rotviz/assets" "$work/"; fi
  where=$(head -n 1 "$block" | sed 's/^# //')
  grep -v '^[[:space:]]*#' "$block" | grep -Eq "$calls_rotviz" || continue
  if [[ -f ${block%.sh}.skip ]]; then
    echo "readme: skip $where $(cat "${block%.sh}.skip")"
    skipped=$((skipped + 1))
    continue
  fi
  echo "readme: run $where"
  if (cd "$work" && timeout 600 bash -e -o pipefail "$block" >"$tmp/out" 2>&1); then
    ran=$((ran + 1))
  else
    echo "readme: FAILED $where (exit $?); its output:" >&2
    tail -n 20 "$tmp/out" >&2
    sed 's/^/  | /' "$block" >&2
    failed=$((failed + 1))
  fi
done
echo "readme: $ran blocks ran, $skipped skipped, $failed failed"
[[ $ran -gt 0 && $failed -eq 0 ]]
