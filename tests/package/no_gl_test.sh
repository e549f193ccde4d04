#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# rotviz starts at once: the program itself needs no GL library, `analyze` and `diff` load none,
# and a command that draws still works, through rotviz-draw (rotviz/app/cli/drawing_program.hpp).
# rotviz-draw links no GL library either: it opens libEGL or libOSMesa when it makes a context
# (rotviz/render/gl/gl.hpp), so its commands that do not draw load no Mesa and no libLLVM.
#   no_gl_test.sh ROTVIZ ROTVIZ_DRAW
set -euo pipefail
rotviz=$(realpath "$1")
draw=$(realpath "$2")
fail() { echo "no_gl_test: $*" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
gl='libOSMesa|libLLVM|libGL|libglapi|libgallium|imgui'
needed=$(readelf -d "$rotviz" | sed -n 's/.*Shared library: \[\(.*\)\]/\1/p')
! grep -Eq "$gl" <<<"$needed" || fail "rotviz needs $(grep -E "$gl" <<<"$needed" | tr '\n' ' ')"
# libcrypto (pixel digests of hash libraries) is rotviz-draw's: loading it was most of analyze's start-up.
! grep -q libcrypto <<<"$needed" || fail "rotviz needs libcrypto (pixel_hash.cpp was linked in)"
loaded() { LD_DEBUG=files "$@" 2>&1 >/dev/null | sed -n 's/.*file=\([^ ]*\) \[0\];  \(needed\|dynamically loaded\) by.*/\1/p' | sort -u; }
libs=$(loaded "$rotviz" analyze --json)
! grep -Eq "$gl" <<<"$libs" || fail "rotviz analyze loads $(grep -E "$gl" <<<"$libs" | tr '\n' ' ')"
"$rotviz" analyze --axis 0,0,1 --angle 90 --json | grep -Eq '"angle_deg": (90|89\.99999999)' || fail "analyze gives the wrong angle"
libs=$(cd "$tmp" && loaded "$rotviz" render -q --width 64 --height 36 -o fig.png)
grep -q libLLVM <<<"$libs" || fail "rotviz render did not load llvmpipe's libLLVM (did it draw?)"
# rotviz-draw: no GL library needed; a command of it that draws nothing loads none.
draw_needed=$(readelf -d "$draw" | sed -n 's/.*Shared library: \[\(.*\)\]/\1/p')
! grep -Eq "$gl|libEGL" <<<"$draw_needed" || fail "rotviz-draw needs $(grep -E "$gl|libEGL" <<<"$draw_needed" | tr '\n' ' ')"
libs=$(cd "$tmp" && loaded "$rotviz" scene --help)
! grep -Eq "$gl|libEGL" <<<"$libs" || fail "rotviz scene --help loads $(grep -E "$gl|libEGL" <<<"$libs" | tr '\n' ' ')"
"$rotviz" diff "$tmp/fig.png" "$tmp/fig.png" >/dev/null || fail "the figure rotviz render wrote does not decode"
libs=$(loaded "$rotviz" diff "$tmp/fig.png" "$tmp/fig.png")
! grep -Eq "$gl" <<<"$libs" || fail "rotviz diff loads the GL stack"
# A hash library is still written and checked through rotviz (the command runs in rotviz-draw).
mkdir "$tmp/g" && cp "$tmp/fig.png" "$tmp/g/"
"$rotviz" golden hash "$tmp/g" > "$tmp/lib.json" 2>/dev/null || fail "rotviz golden hash failed"
"$rotviz" diff --hashes "$tmp/lib.json" "$tmp/g" >/dev/null 2>&1 || fail "rotviz diff --hashes failed"
echo "no_gl_test: rotviz needs $(wc -l <<<"$needed") libraries, none of GL; render runs through rotviz-draw"
