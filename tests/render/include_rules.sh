#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The rules between the folders of rotviz/ (docs/design/layout.md), checked on the includes:
# core/ includes nothing else of rotviz, text/ nothing but itself, render/ nothing of app/.
# Inside render/: figure/ includes neither backend nor image/; image/ includes
# nothing of rotviz but text/; gl/ and vector/ never include each other. app/: each folder includes only
# the app folders below it (the table below); output/ is the only folder that includes a backend
# (render/gl, render/vector), and no other folder reaches one through the headers it includes;
# nothing in app/ reaches a GL header at all. The files at app/'s root (main.cpp, the light
# program's stand-ins) are the programs and may include anything.
# (The CMake libraries, one per folder, enforce the same at link time.)
set -euo pipefail
root=${1:?usage: include_rules.sh REPO_ROOT}
cd "$root"
fail=0
violation() { echo "include rule: $1"; fail=1; }
# Breaks of the app/ rules that are known and still to be removed: none now (render and animate
# write through output/'s write_figure and FrameWriter; scene/ checks captions with
# render/figure/caption.hpp). Each would be "FOLDER: HEADER"; the test fails when one no longer
# occurs, so that the list only shrinks.
declare -A pending=()
declare -A pending_seen=()
backend_violation() {  # FOLDER HEADER MESSAGE
  if [ -n "${pending["$1: $2"]:-}" ]; then
    pending_seen["$1: $2"]=1
  else
    violation "$3"
  fi
}

rooted() { { grep -ho '#include "rotviz/[^"]*"' "$@" 2>/dev/null || true; } | sed 's/#include "\(.*\)"/\1/' | sort -u; }

# core ← render ← app, and text/ below them all.
for f in $(find rotviz/core -name '*.?pp'); do
  grep -Hn '#include "rotviz/' "$f" | grep -v '#include "rotviz/core/' && violation "$f includes more of rotviz than core/ (Eigen only)"
done
for f in $(find rotviz/text -name '*.?pp'); do
  grep -Hn '#include "rotviz/' "$f" | grep -v '#include "rotviz/text/' && violation "$f includes more of rotviz than text/"
done
for f in $(find rotviz/render -name '*.?pp'); do
  grep -Hn '#include "rotviz/app/' "$f" && violation "$f (render/) includes app/"
done
# app/'s root holds the programs (main.cpp, the light program's stand-ins): sources only, which
# nothing includes.
for f in rotviz/app/*.?pp; do
  case "$f" in *.hpp) violation "$f: a header at app/'s root (it belongs to a folder)" ;; esac
  grep -rln "#include \"$f\"" rotviz tests python bench fuzz && violation "$f, a program's source, is included"
done

for f in rotviz/render/figure/*; do
  grep -Hn '#include "rotviz/render/\(gl\|vector\|image\)/' "$f" && violation "$f includes a backend or image/"
done
for f in rotviz/render/image/*; do
  grep -Hn '#include "rotviz/' "$f" | grep -v '#include "rotviz/\(render/image\|text\)/' &&
    violation "$f includes more of rotviz than image/ and text/"
done
if [ -d rotviz/render/vector ]; then
  for f in rotviz/render/vector/*; do
    grep -Hn '#include "rotviz/render/gl/' "$f" && violation "$f includes the GL backend"
  done
fi
for f in rotviz/render/gl/*.?pp; do
  grep -Hn '#include "rotviz/render/vector/' "$f" && violation "$f includes the vector backend"
done

# app/: the folders each folder may include (besides core and render; itself always).
declare -A may=(
  [base]=""
  [cli]="base"
  [scene]="base"
  [flags]="scene base"
  [output]="scene base"
  [analyze]="output flags scene cli base"
  [figures]="output flags scene cli base"
  [golden]="output flags scene cli base"
  [explore]="analyze output flags scene cli base"  # analyze: /analysis.json is `rotviz analyze --json`
)
for dir in rotviz/app/*/; do
  folder=$(basename "$dir")
  [ -n "${may[$folder]+set}" ] || violation "rotviz/app/$folder/ is a folder the rules do not know (add it to the table)"
done
checked=0
for folder in "${!may[@]}"; do
  files=$(ls rotviz/app/"$folder"/*.?pp 2>/dev/null || true)
  [ -n "$files" ] || { violation "no sources in rotviz/app/$folder/"; continue; }
  for f in $files; do
    checked=$((checked + 1))
    for target in $(grep -ho '#include "rotviz/app/[a-z_]*/' "$f" | sed 's|.*rotviz/app/\([a-z_]*\)/|\1|' | sort -u); do
      [ "$target" = "$folder" ] && continue
      case " ${may[$folder]} " in
        *" $target "*) ;;
        *) violation "$f ($folder/) includes rotviz/app/$target/: $folder/ may include only: ${may[$folder]:-nothing of app}" ;;
      esac
    done
  done
done

# Only output/ (and the programs at the root) include a backend, also not through the headers a
# folder includes (followed transitively); nothing in app/ reaches a GL header.
backend='#include "rotviz/render/\(gl\|vector\)/'
gl_header='#include <\(GL/\|GL\b\|EGL/\|imgui\)\|#include "rotviz/render/gl/\(gl\|gl_objects\|imgui_backend\|msaa_resolve\|covered_region\)\.hpp"\|#include "rotviz/render/gl/shaders/'
grep -Hn "$gl_header" rotviz/app/*.cpp rotviz/app/*/*.?pp && violation "app/ includes a GL header"
# The include graph of rotviz/, read once: includes[file] = the rotviz headers it includes.
declare -A includes=()
while IFS=: read -r file header; do
  includes[$file]+=" $header"
done < <(grep -ro '#include "rotviz/[^"]*"' rotviz | sed 's/#include "\(.*\)"/\1/')
reached() {  # every rotviz header reached from the files $@, transitively
  declare -A seen=()
  local queue="" next h f
  for f in "$@"; do queue="$queue ${includes[$f]:-}"; done
  while [ -n "${queue// /}" ]; do
    next=""
    for h in $queue; do
      [ -n "${seen[$h]:-}" ] && continue
      seen[$h]=1
      echo "$h"
      next="$next ${includes[$h]:-}"
    done
    queue=$next
  done
}
reached_count=0
for folder in "${!may[@]}"; do
  files=$(ls rotviz/app/"$folder"/*.?pp 2>/dev/null || true)
  [ -n "$files" ] || continue
  headers=$(reached $files)
  reached_count=$((reached_count + $(wc -w <<<"$headers")))
  for h in $headers; do
    [ -f "$h" ] || continue
    if grep -Hn "$gl_header" "$h"; then violation "$folder/ reaches a GL header through $h"; fi
  done
  [ "$folder" = output ] && continue
  for h in $headers; do
    case "$h" in rotviz/app/* | rotviz/render/figure/* | rotviz/render/image/* | rotviz/core/*) ;; *) continue ;; esac
    [ -f "$h" ] || continue
    if grep -q "$backend" "$h"; then
      backend_violation "$folder" "$h" "$folder/ reaches a backend through $h (only output/ may include one)"
    fi
  done
  for h in $(rooted $files); do
    case "$h" in rotviz/render/gl/* | rotviz/render/vector/*)
      backend_violation "$folder" "$h" "$folder/ includes $h: only output/ may include a backend ($(grep -l "#include \"$h\"" $files | tr '\n' ' '))" ;;
    esac
  done
done
for key in "${!pending[@]}"; do
  [ -n "${pending_seen[$key]:-}" ] || violation "\"$key\" is listed as pending but holds now: remove it from the list"
done
[ ${#pending_seen[@]} -eq 0 ] || echo "include rules: ${#pending_seen[@]} known breaks still pending: $(printf '%s; ' "${!pending_seen[@]}")"
[ $fail -eq 0 ] && echo "include rules hold ($checked app files in ${#may[@]} folders, $reached_count headers reached)"
exit $fail
