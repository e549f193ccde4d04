#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs a build into a temporary prefix and builds tests/package/consumer against it, with
# CMake (find_package(rotviz CONFIG)) and with pkg-config, then runs what it built.
#   install_test.sh full BUILD_DIR          the build under test (rotviz::core and rotviz::render)
#   install_test.sh core-only SOURCE_DIR    configures SOURCE_DIR with -DROTVIZ_CORE_ONLY=ON where
#                                           nothing but Eigen can be found, builds and installs it
set -euo pipefail
mode=$1 dir=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
fail() { echo "install_test ($mode): $*" >&2; exit 1; }
launcher=()
[[ -n ${CCACHE_DIR:-} ]] && command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

if [[ $mode == core-only ]]; then
  # Every other dependency made unfindable: a lookup of any of them fails the configure.
  # Debug (no optimisation): what is tested is the configuration, and -O0 compiles Eigen fastest.
  PKG_CONFIG=/bin/false cmake -S "$dir" -B "$tmp/build" -G Ninja "${launcher[@]}" -DCMAKE_BUILD_TYPE=Debug \
    -DROTVIZ_CORE_ONLY=ON -DROTVIZ_BUILD_TESTS=OFF -DROTVIZ_BUILD_BENCH=OFF \
    -DCMAKE_DISABLE_FIND_PACKAGE_PkgConfig=ON -DCMAKE_DISABLE_FIND_PACKAGE_CLI11=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_tomlplusplus=ON -DCMAKE_DISABLE_FIND_PACKAGE_glm=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON -DCMAKE_DISABLE_FIND_PACKAGE_PNG=ON \
    -DCMAKE_DISABLE_FIND_PACKAGE_ZLIB=ON -DCMAKE_DISABLE_FIND_PACKAGE_tinyobjloader=ON \
    >"$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log" >&2; fail "core-only configure failed"; }
  cmake --build "$tmp/build" >"$tmp/build.log" 2>&1 || { tail -30 "$tmp/build.log" >&2; fail "core-only build failed"; }
  dir=$tmp/build
fi
cmake --install "$dir" --prefix "$prefix" >/dev/null
lib=lib/$(dpkg-architecture -qDEB_HOST_MULTIARCH)  # Debian's multiarch folder, under any prefix

# What the install holds.
for f in include/rotviz/core/analysis.hpp include/rotviz/version.hpp $lib/librotviz_core.a \
         $lib/cmake/rotviz/rotvizConfig.cmake $lib/cmake/rotviz/rotvizConfigVersion.cmake $lib/pkgconfig/rotviz-core.pc; do
  [[ -f $prefix/$f ]] || fail "missing $f"
done
full_files=(bin/rotviz lib/rotviz/rotviz-draw $lib/librotviz_gl.a $lib/librotviz_figure.a $lib/librotviz_image.a $lib/librotviz_vector.a
            $lib/librotviz_render.a include/rotviz/render/gl/renderer.hpp include/rotviz/render/draw.hpp
            $lib/librotviz_scene.a include/rotviz/scene/scene_file.hpp $lib/pkgconfig/rotviz-scene.pc
            $lib/pkgconfig/rotviz-render.pc share/man/man1/rotviz.1.gz share/man/man1/rotviz-render.1.gz
            share/man/man1/rotviz-golden.1.gz share/bash-completion/completions/rotviz
            share/zsh/vendor-completions/_rotviz share/fish/vendor_completions.d/rotviz.fish
            share/rotviz/assets/scenes/reference.toml)
for f in "${full_files[@]}"; do
  if [[ $mode == full ]]; then [[ -e $prefix/$f ]] || fail "missing $f"
  else [[ ! -e $prefix/$f ]] || fail "a core-only install holds $f"; fi
done

# Every rotviz header an installed header includes is installed too.
while read -r h; do
  for inc in $(grep -ho '#include "rotviz/[^"]*"' "$h" | sed 's/#include "\(.*\)"/\1/'); do
    [[ -f $prefix/include/$inc ]] || fail "${h#"$prefix/"} includes $inc, which is not installed"
  done
done < <(find "$prefix/include/rotviz" -name '*.hpp')
[[ $mode == core-only ]] || ! find "$prefix/include/rotviz/app" -name '*.hpp' 2>/dev/null | grep . \
  || fail "the programs' own headers (rotviz/app) are installed"

# CMake: find_package(rotviz CONFIG).
with_render=$([[ $mode == full ]] && echo ON || echo OFF)
cmake -S "$here/consumer" -B "$tmp/consumer" -G Ninja "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DWITH_RENDER=$with_render >"$tmp/c.log" 2>&1 || { cat "$tmp/c.log" >&2; fail "consumer configure failed"; }
cmake --build "$tmp/consumer" >"$tmp/b.log" 2>&1 || { cat "$tmp/b.log" >&2; fail "consumer build failed"; }
out=$("$tmp/consumer/core_user") || fail "core_user failed: $out"
[[ $out == "rotviz "*": angle 90.000000 deg, axis 0.000 0.000 1.000" ]] || fail "core_user printed: $out"
if [[ $mode == full ]]; then
  "$tmp/consumer/render_user" "$tmp/fig.png" >/dev/null || fail "render_user failed"
  "$prefix/bin/rotviz" diff "$tmp/fig.png" "$tmp/fig.png" || fail "render_user's PNG does not decode"
else
  # A core-only install must refuse the render component, with a message.
  if cmake -S "$here/consumer" -B "$tmp/consumer2" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DWITH_RENDER=ON >"$tmp/c2.log" 2>&1; then
    fail "find_package(rotviz COMPONENTS render) succeeded on a core-only install"
  fi
fi

# pkg-config: the same program from the .pc file alone.
export PKG_CONFIG_PATH=$prefix/$lib/pkgconfig
[[ $(pkg-config --modversion rotviz-core) == "$(sed -n 's/^Version: //p' "$prefix/$lib/pkgconfig/rotviz-core.pc")" ]] || fail "pkg-config rotviz-core"
# shellcheck disable=SC2046
g++ -std=c++20 -O1 "$here/consumer/core_user.cpp" $(pkg-config --cflags --libs rotviz-core) -o "$tmp/core_user_pc" \
  || fail "building with pkg-config rotviz-core failed"
"$tmp/core_user_pc" >/dev/null || fail "core_user built with pkg-config failed"
if [[ $mode == full ]]; then
  pkg-config --exists --print-errors rotviz-render || fail "pkg-config rotviz-render"
  # shellcheck disable=SC2046
  g++ -std=c++20 -O1 "$here/consumer/render_user.cpp" $(pkg-config --cflags --libs rotviz-render) -o "$tmp/render_user_pc" \
    || fail "building with pkg-config rotviz-render failed"
  "$tmp/render_user_pc" "$tmp/fig_pc.png" >/dev/null || fail "render_user built with pkg-config failed"
  cmp -s "$tmp/fig.png" "$tmp/fig_pc.png" || fail "render_user gives other pixels built with pkg-config"
  # The installed example (rotviz::scene and rotviz::render) from rotviz-scene.pc alone: a shipped
  # scene drawn, and a bad one refused in one line naming the key.
  pkg-config --exists --print-errors rotviz-scene || fail "pkg-config rotviz-scene"
  # shellcheck disable=SC2046
  g++ -std=c++20 -O1 "$prefix/share/doc/rotviz/examples/consumer/figure.cpp" $(pkg-config --cflags --libs rotviz-scene) \
    -o "$tmp/figure_pc" || fail "building the example consumer with pkg-config rotviz-scene failed"
  (cd "$tmp" && ./figure_pc "$prefix/share/rotviz/assets/scenes/rodrigues.toml") >/dev/null || fail "the example consumer failed"
  "$prefix/bin/rotviz" diff "$tmp/rodrigues.png" "$tmp/rodrigues.png" >/dev/null || fail "the example's PNG does not decode"
  printf '[rotation]\nmatrix = [1, 0, 0, 0, 1, 0, 0, 0, -1]\n' >"$tmp/mirror.toml"
  if (cd "$tmp" && ./figure_pc mirror.toml) 2>"$tmp/mirror.err"; then fail "the example drew a reflection"; fi
  grep -qx 'figure: mirror.toml:2: rotation.matrix: not a rotation .*reflection' "$tmp/mirror.err" \
    || fail "the example's refusal: $(cat "$tmp/mirror.err")"
  [[ ! -e $tmp/mirror.png ]] || fail "the example wrote a PNG of a refused scene"
fi
echo "install_test ($mode): ok"
