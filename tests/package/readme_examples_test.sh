#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's examples, run as written against an install: installs BUILD_DIR into a temporary
# prefix, puts its bin/ first on PATH, copies its share/rotviz/assets into an empty folder (as the
# README tells an installed user to) and runs there, in README order, every ```sh block that
# calls rotviz, each as one `bash -e -o pipefail` script. Blocks that do not call rotviz (the
# set-up, the developers' scripts) are not examples of the program and are left out. The one
# marker, an HTML comment on the line right above the opening fence, skips a block:
#     <!-- readme-test: skip (needs a cluster) -->
# for what cannot run on one machine (Slurm); the reason in parentheses is printed. An example
# that is meant to fail belongs in a plain ``` block (a transcript), which is never run.
#   readme_examples_test.sh README.md BUILD_DIR
set -euo pipefail
readme=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
build=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
mkdir "$tmp/work" "$tmp/blocks"
cp -r "$tmp/prefix/share/rotviz/assets" "$tmp/work/"
export PATH=$tmp/prefix/bin:$PATH

# Split the README into blocks: blocks/NNN.sh (with the README line in its first comment) and
# blocks/NNN.skip holding the reason of a skip marker.
awk -v dir="$tmp/blocks" '
  /^```sh[[:space:]]*$/ && !inside {
    inside = 1; n++; file = sprintf("%s/%03d.sh", dir, n)
    printf "# README.md line %d\n", NR > file
    if (prev ~ /^<!-- readme-test: skip/) { reason = prev; sub(/^<!-- readme-test: skip */, "", reason); sub(/ *-->.*/, "", reason); print reason > sprintf("%s/%03d.skip", dir, n) }
    next
  }
  /^```/ && inside { inside = 0; close(file); next }
  inside { print > file }
  { prev = $0 }' "$readme"

ran=0 skipped=0 failed=0
calls_rotviz='(^|[][:space:];|&(`$"'"'"'])rotviz([[:space:]]|$)'  # rotviz as a command word, also quoted
for block in "$tmp"/blocks/*.sh; do
  where=$(head -n 1 "$block" | sed 's/^# //')
  grep -v '^[[:space:]]*#' "$block" | grep -Eq "$calls_rotviz" || continue
  if [[ -f ${block%.sh}.skip ]]; then
    echo "readme: skip $where $(cat "${block%.sh}.skip")"
    skipped=$((skipped + 1))
    continue
  fi
  echo "readme: run $where"
  if (cd "$tmp/work" && timeout 600 bash -e -o pipefail "$block" >"$tmp/out" 2>&1); then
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
