#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# `cpack -G DEB` of the build under test: the three packages (rotviz, librotviz-dev,
# python3-rotviz), their Depends, files and lintian's verdict; then all three unpacked into a
# scratch root (dpkg -x) and used from there with STIX General hidden from fontconfig: the
# programs draw with a stand-in serif and one warning, a font the user names is still refused,
# the Python module draws, and the installed example consumer builds against the unpacked
# library and draws its PNG and SVG.
#   deb_test.sh BUILD_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
fail() { echo "deb_test: $*" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
(cd "$tmp" && cpack --config "$build/CPackConfig.cmake" -G DEB -B "$tmp/out" >"$tmp/cpack.log" 2>&1) \
  || { cat "$tmp/cpack.log" >&2; fail "cpack failed"; }
deb() { ls "$tmp"/out/"$1"_*.deb 2>/dev/null || fail "cpack made no $1 package: $(ls "$tmp/out")"; }
main=$(deb rotviz) dev=$(deb librotviz-dev) py=$(deb python3-rotviz)
version=$(dpkg-deb -f "$main" Version)
arch=$(dpkg-architecture -qDEB_HOST_MULTIARCH)

# Depends: each package's own runtime needs.
has_depend() {  # PACKAGE_FILE NAME…
  local depends
  depends=$(dpkg-deb -f "$1" Depends)
  for d in "${@:2}"; do
    sed 's/, /\n/g' <<<"$depends" | awk '{print $1}' | grep -qxF "$d" || fail "$(basename "$1"): Depends lacks $d: $depends"
  done
}
# The GL contexts' libraries are opened, not linked (rotviz/render/gl/gl.hpp): named by hand, for
# the two contexts this build has.
has_depend "$main" libegl1 libegl-mesa0 libosmesa6 libc6 libpng16-16 libdeflate0 fonts-dejavu-core fonts-stix
has_depend "$dev" rotviz libeigen3-dev libglm-dev libosmesa6-dev libimgui-dev libstb-dev libdeflate-dev libpng-dev \
  zlib1g-dev libfontconfig-dev libcairo2-dev libtomlplusplus-dev libtinyobjloader-dev
has_depend "$py" python3 python3-numpy libegl1 libegl-mesa0 libosmesa6 fonts-stix
[[ $(dpkg-deb -f "$dev" Depends) == *"rotviz (= $version)"* ]] || fail "librotviz-dev does not depend on rotviz (= $version)"
[[ $(dpkg-deb -f "$main" Recommends) == *ffmpeg* ]] || fail "ffmpeg is not recommended"

# Files: the runtime package holds no development file, the -dev package no program.
for d in "$main" "$dev" "$py"; do dpkg-deb -c "$d" | awk '{print $6}' >"$d.list"; done
contents() { cat "$1.list"; }  # (grep -q on dpkg-deb's pipe would break it: pipefail)
for f in ./usr/bin/rotviz ./usr/lib/rotviz/rotviz-draw ./usr/share/man/man1/rotviz.1.gz \
         ./usr/share/bash-completion/completions/rotviz ./usr/share/rotviz/assets/scenes/reference.toml \
         ./usr/share/doc/rotviz/copyright ./usr/share/doc/rotviz/changelog.gz; do
  contents "$main" | grep -qxF -- "$f" || fail "rotviz lacks $f"
done
# (except the golden-only CMake package in share/rotviz/cmake: golden-image CI needs the program
# and rotviz_add_golden_test(), no library; cmake/rotvizGoldenConfig.cmake.in)
! contents "$main" | grep -E '\.(hpp|a|pc|cmake)$' | grep -v '^\./usr/share/rotviz/cmake/' ||
  fail "the rotviz package holds development files (above)"
for f in rotvizConfig.cmake rotvizConfigVersion.cmake RotvizGolden.cmake; do
  contents "$main" | grep -qxF -- "./usr/share/rotviz/cmake/$f" || fail "rotviz lacks the golden-only CMake package's $f"
done
for f in ./usr/include/rotviz/core/analysis.hpp ./usr/include/rotviz/render/draw.hpp \
         "./usr/lib/$arch/cmake/rotviz/rotvizConfig.cmake" "./usr/lib/$arch/pkgconfig/rotviz-core.pc" \
         "./usr/lib/$arch/pkgconfig/rotviz-render.pc" "./usr/lib/$arch/librotviz_vector.a" \
         ./usr/include/rotviz/scene/scene_file.hpp "./usr/lib/$arch/librotviz_scene.a" \
         "./usr/lib/$arch/pkgconfig/rotviz-scene.pc" \
         ./usr/share/doc/rotviz/examples/consumer/CMakeLists.txt ./usr/share/doc/librotviz-dev/copyright; do
  contents "$dev" | grep -qxF -- "$f" || fail "librotviz-dev lacks $f"
done
! contents "$dev" | grep -E '^\./usr/bin/' || fail "librotviz-dev holds programs (above)"
contents "$py" | grep -qE '^\./usr/lib/python3/dist-packages/rotviz/_rotviz\.cpython-[0-9]+-.*\.so$' \
  || fail "python3-rotviz lacks the extension under /usr/lib/python3/dist-packages: $(contents "$py")"
# Every installed header belongs to an installed library: include/rotviz/ROOM/… to librotviz_ROOM.a
# (render/ROOM/… to librotviz_ROOM.a, render/draw.hpp to librotviz_render.a, text/… — header-only
# name tables of render/figure's option names — to librotviz_figure.a); version.hpp is constants only.
while read -r h; do
  rel=${h#./usr/include/rotviz/}
  case $rel in
    version.hpp) continue ;;
    render/*/*) lib=${rel#render/}; lib=${lib%%/*} ;;
    render/*) lib=render ;;
    text/*) lib=figure ;;
    */*) lib=${rel%%/*} ;;
    *) fail "installed header $h belongs to no library" ;;
  esac
  contents "$dev" | grep -qxF "./usr/lib/$arch/librotviz_$lib.a" || fail "installed header $h: no librotviz_$lib.a is installed"
done < <(contents "$dev" | grep '^\./usr/include/.*\.hpp$')

# lintian: no error and no warning (cmake/debian/lintian-overrides names and justifies any tag kept).
lintian --fail-on error,warning --suppress-tags-from-file "$(dirname "$0")/../../cmake/debian/lintian-overrides" \
  "$main" "$dev" "$py" >"$tmp/lintian.log" 2>&1 || { cat "$tmp/lintian.log" >&2; fail "lintian"; }

# The three packages in a scratch root.
root=$tmp/root
for d in "$main" "$dev" "$py"; do dpkg-deb -x "$d" "$root"; done
r=$root/usr/bin/rotviz
[[ $("$r" --version) == "rotviz $version" ]] || fail "rotviz --version: $("$r" --version)"
"$r" analyze --json >/dev/null || fail "the packaged rotviz analyze failed"

# STIX General hidden: fontconfig's own configuration with every STIX file rejected.
cat >"$tmp/no-stix.conf" <<EOF
<?xml version="1.0"?>
<!DOCTYPE fontconfig SYSTEM "urn:fontconfig:fonts.dtd">
<fontconfig>
  <include ignore_missing="yes">/etc/fonts/fonts.conf</include>
  <cachedir>$tmp/fc-cache</cachedir>
  <selectfont><rejectfont><glob>*/stix/*</glob><glob>*STIX*</glob></rejectfont></selectfont>
</fontconfig>
EOF
export FONTCONFIG_FILE=$tmp/no-stix.conf
! fc-list : family | grep -qi stix || fail "the test's fontconfig still lists STIX: $(fc-list : family | grep -i stix)"
(cd "$tmp" && "$r" render "$root/usr/share/rotviz/assets/scenes/reference.toml" -q --width 320 --height 180 -o fig.png) \
  2>"$tmp/render.err" || { cat "$tmp/render.err" >&2; fail "the packaged rotviz render failed without STIX"; }
[[ $(wc -l <"$tmp/render.err") -eq 1 ]] && grep -q '^rotviz: warning: label font "STIXGeneral" is not installed (Debian: fonts-stix); the labels use "' "$tmp/render.err" \
  || fail "without STIX, render's stderr is not one warning line: $(cat "$tmp/render.err")"
"$r" diff "$tmp/fig.png" "$tmp/fig.png" >/dev/null || fail "the packaged render wrote no PNG"
# A font the user names is refused, with one line and nothing written.
if (cd "$tmp" && "$r" render -q --width 96 --height 54 --label-font "No Such Serif" -o named.png) 2>"$tmp/named.err"; then
  fail "a missing font named by --label-font was accepted"
fi
[[ $(wc -l <"$tmp/named.err") -eq 1 && ! -e $tmp/named.png ]] || fail "--label-font of a missing font: $(cat "$tmp/named.err")"
grep -q 'No Such Serif' "$tmp/named.err" || fail "the refusal does not name the font: $(cat "$tmp/named.err")"

# The Python module of python3-rotviz, from the scratch root, without STIX.
(cd "$tmp" && PYTHONPATH=$root/usr/lib/python3/dist-packages /usr/bin/python3 -c "
import rotviz, sys
assert rotviz.__file__.startswith('$root/'), rotviz.__file__
f = rotviz.render(width=160, height=90)
assert f.shape == (90, 160, 3) and f.any()
print(f.shape)") >"$tmp/py.log" 2>&1 || { cat "$tmp/py.log" >&2; fail "python3-rotviz from the scratch root"; }

# The installed example, built against the unpacked librotviz-dev.
launcher=()
[[ -n ${CCACHE_DIR:-} ]] && command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cp -r "$root/usr/share/doc/rotviz/examples/consumer" "$tmp/consumer"
cmake -S "$tmp/consumer" -B "$tmp/consumer/build" -G Ninja "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$root/usr" >"$tmp/c.log" 2>&1 || { cat "$tmp/c.log" >&2; fail "the example consumer's configure failed"; }
grep -q "$root/usr/lib/$arch/cmake/rotviz" "$tmp/consumer/build/CMakeCache.txt" || fail "the example found another rotviz package"
cmake --build "$tmp/consumer/build" >"$tmp/b.log" 2>&1 || { cat "$tmp/b.log" >&2; fail "the example consumer's build failed"; }
(cd "$tmp/consumer" && ./build/figure "$root/usr/share/rotviz/assets/scenes/rodrigues.toml") >"$tmp/run.log" 2>&1 \
  || { cat "$tmp/run.log" >&2; fail "the example consumer failed"; }
"$r" diff "$tmp/consumer/rodrigues.png" "$tmp/consumer/rodrigues.png" >/dev/null || fail "the example's PNG does not decode"
grep -q '<svg' "$tmp/consumer/rodrigues.svg" || fail "the example's SVG is not an SVG"
echo "deb_test: $(basename "$main") $(basename "$dev") $(basename "$py"): lintian clean; without STIX: $(cat "$tmp/render.err")"
