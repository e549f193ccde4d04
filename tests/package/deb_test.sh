#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `cpack -G DEB` of the build under test: the package's Depends (computed by dpkg-shlibdeps, plus
# the fonts), its files, and the programs unpacked from it (moved out of /usr: they find
# rotviz-draw relative to themselves) analysing, drawing and printing their version.
#   deb_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
fail() { echo "deb_test: $*" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$tmp/out" >"$tmp/cpack.log" 2>&1) \
  || { cat "$tmp/cpack.log" >&2; fail "cpack failed"; }
deb=$(ls "$tmp"/out/rotviz_*.deb)
depends=$(dpkg-deb -f "$deb" Depends)
for d in libosmesa6 libc6 libstdc++6 libpng16-16 libdeflate0 fonts-dejavu-core; do
  sed 's/, /\n/g' <<<"$depends" | awk '{print $1}' | grep -qxF "$d" || fail "Depends lacks $d: $depends"
done
[[ $(dpkg-deb -f "$deb" Recommends) == *ffmpeg* ]] || fail "ffmpeg is not recommended"
contents=$(dpkg-deb -c "$deb" | awk '{print $NF}')
for f in ./usr/bin/rotviz ./usr/lib/rotviz/rotviz-draw ./usr/share/man/man1/rotviz.1.gz \
         ./usr/share/bash-completion/completions/rotviz ./usr/share/rotviz/assets/scenes/reference.toml \
         ./usr/share/doc/rotviz/LICENSE ./usr/include/rotviz/core/analysis.hpp ./usr/lib/cmake/rotviz/rotvizConfig.cmake \
         ./usr/lib/pkgconfig/rotviz-core.pc ./usr/lib/pkgconfig/rotviz-render.pc; do
  grep -qx -- "$f" <<<"$contents" || fail "the package lacks $f"
done
dpkg-deb -x "$deb" "$tmp/root"
r=$tmp/root/usr/bin/rotviz
[[ $("$r" --version) == "rotviz $(dpkg-deb -f "$deb" Version)" ]] || fail "rotviz --version: $("$r" --version)"
"$r" analyze --json >/dev/null || fail "the packaged rotviz analyze failed"
(cd "$tmp" && "$r" render "$tmp/root/usr/share/rotviz/assets/scenes/reference.toml" -q --width 96 --height 54 -o fig.png) \
  || fail "the packaged rotviz render failed"
"$r" diff "$tmp/fig.png" "$tmp/fig.png" >/dev/null || fail "the packaged render wrote no PNG"
echo "deb_test: $(basename "$deb"), Depends: $depends"
