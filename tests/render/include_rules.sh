#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The rules between the rooms of rotviz/render (DESIGN.md, LAYOUT.md), checked on the includes:
# figure/ includes neither backend nor image/; image/ includes nothing of render/; gl/ and
# vector/ never include each other; app/ includes no GL header, directly or through a rotviz
# header it includes; the explorer (app/explore_*) includes no backend header at all, directly
# or through a rotviz header: it uses the figure model and app/figure_output.hpp (issue 15).
# (The CMake libraries enforce the same at link time.)
set -euo pipefail
root=${1:?usage: include_rules.sh REPO_ROOT}
cd "$root"
fail=0
violation() { echo "include rule: $1"; fail=1; }

rooted() { { grep -ho '#include "rotviz/[^"]*"' "$@" 2>/dev/null || true; } | sed 's/#include "\(.*\)"/\1/' | sort -u; }

for f in rotviz/render/figure/*; do
  grep -Hn '#include "rotviz/render/\(gl\|vector\|image\)/' "$f" && violation "$f includes a backend or image/"
done
for f in rotviz/render/image/*; do
  grep -Hn '#include "rotviz/render/\(gl\|vector\|figure\)/' "$f" && violation "$f includes another room"
done
if [ -d rotviz/render/vector ]; then
  for f in rotviz/render/vector/*; do
    grep -Hn '#include "rotviz/render/gl/' "$f" && violation "$f includes the GL backend"
  done
fi
for f in rotviz/render/gl/*.?pp; do
  grep -Hn '#include "rotviz/render/vector/' "$f" && violation "$f includes the vector backend"
done

# app/: no GL header, also not through the rotviz headers it includes (followed transitively).
gl_header='#include <\(GL/\|GL\b\|EGL/\|imgui\)\|#include "rotviz/render/gl/\(gl\|gl_objects\|imgui_backend\|msaa_resolve\|covered_region\)\.hpp"\|#include "rotviz/render/gl/shaders/'
grep -Hn "$gl_header" rotviz/app/*/* rotviz/app/*.cpp && violation "app/ includes a GL header"
declare -A seen=()
queue=$(rooted rotviz/app/*/* rotviz/app/*.cpp)
while [ -n "$queue" ]; do
  next=""
  for h in $queue; do
    [ -n "${seen[$h]:-}" ] && continue
    seen[$h]=1
    [ -f "$h" ] || continue
    if grep -Hn "$gl_header" "$h"; then violation "app/ reaches a GL header through $h"; fi
    next="$next $(rooted "$h")"
  done
  queue=$(echo $next)
done

# The explorer: no header of rotviz/render/gl/ or rotviz/render/vector/, also not transitively.
backend='#include "rotviz/render/\(gl\|vector\)/'
explorer=$(ls rotviz/app/explore/*.?pp)
[ -n "$explorer" ] || violation "no explorer sources found under rotviz/app/ (explore_*.cpp)"
grep -Hn "$backend" $explorer && violation "the explorer includes a backend header"
declare -A seen_explorer=()
queue=$(rooted $explorer)
while [ -n "$queue" ]; do
  next=""
  for h in $queue; do
    [ -n "${seen_explorer[$h]:-}" ] && continue
    seen_explorer[$h]=1
    [ -f "$h" ] || continue
    if grep -Hn "$backend" "$h"; then violation "the explorer reaches a backend header through $h"; fi
    next="$next $(rooted "$h")"
  done
  queue=$(echo $next)
done
[ $fail -eq 0 ] && echo "include rules hold (${#seen[@]} headers reached from app/, ${#seen_explorer[@]} from the explorer)"
exit $fail
