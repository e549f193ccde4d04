#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages rotviz needs, only those that are missing (idempotent):
#   install-deps.sh           what building the programs and running them need
#   install-deps.sh --test    and what the test suite needs (scripts/test.sh)
#   install-deps.sh --bench   and what the benchmarks need (bench/)
# Runs as root, or through sudo when it is available.
set -euo pipefail

# What a build of the programs and a run need (scripts/run.sh, the `user` preset):
packages=(
  # toolchain
  g++ cmake ninja-build pkg-config
  # core
  libeigen3-dev
  # render: off-screen GL (the EGL context — libegl-mesa0 is Mesa's EGL, llvmpipe included — and
  # the OSMesa one; either may be left out: CMake ROTVIZ_EGL, ROTVIZ_OSMESA), maths, overlay, images (libpng decodes, libdeflate encodes), fonts
  libegl-dev libegl-mesa0 libosmesa6-dev libglm-dev libimgui-dev libstb-dev libdeflate-dev zlib1g-dev libpng-dev fonts-dejavu-core libtinyobjloader-dev
  # app: command line, scene files, JSON
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  # vector figures (rotviz/render/vector): cairo writes PDF and EPS with embedded fonts
  libcairo2-dev
  # label typography (rotviz/render/figure/label_font.cpp): fontconfig finds the label font; STIX General is the default
  libfontconfig-dev fonts-stix
  # untrusted font files are rasterised through FreeType only (rotviz/render/gl/font.cpp, ImGui's FreeType builder)
  libfreetype-dev
  # `rotviz explore`'s web server: cpp-httplib (its pkg-config Cflags turn on TLS, zlib and brotli, whose headers it includes)
  libcpp-httplib-dev libbrotli-dev
  # app: SHA-256 of a golden hash library (rotviz/app/golden/pixel_hash.cpp, OpenSSL's EVP)
  libssl-dev
  # `rotviz animate --video` (scripts/run.sh makes a video)
  ffmpeg
)
# --test: what the test suite, the Python module and the packages' tests add (scripts/test.sh).
test_packages=(
  # Latin Modern, the other label font the tests draw with
  fonts-lmodern
  # vector figures' tests: pdftoppm/pdftotext/pdffonts/pdfinfo, qpdf --check, rsvg-convert, gs on EPS
  poppler-utils qpdf librsvg2-bin ghostscript
  # the --latex and .tikz compile tests (ctest -L latex): pdflatex + graphicx, xcolor, and TikZ (pgf)
  texlive-latex-base texlive-latex-recommended texlive-pictures
  # `rotviz explore`'s browser test (tests/explorer/): headless Chromium driven over the DevTools protocol from Python
  chromium python3-websocket
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # the Python module (python/, built when pybind11 is found), its pytest suite (tests/python) and
  # its wheel (python3 -m build --wheel --no-isolation, installed into a venv by tests/package)
  pybind11-dev python3-dev python3-numpy python3-pytest python3-build python3-setuptools python3-wheel python3-venv
  # tests/golden_workflow: reads the golden report's HTML and JUnit XML back (html.parser, ElementTree)
  python3
  # the sanitizer and fuzz builds (presets asan, fuzz): clang, its ASan/UBSan/libFuzzer runtimes
  # (libclang-rt-14-dev is only a Recommends of clang) and llvm-symbolizer for readable reports
  clang libclang-rt-14-dev llvm
  # packaging (tests/package/): dpkg-shlibdeps for `cpack -G DEB` and its Depends; lintian checks the packages
  dpkg-dev lintian
  # packaging: groff checks the generated man pages
  # zsh and fish parse and run their generated completions (tests/package/cli_reference_test.sh)
  groff-base zsh fish
  # the README's examples (tests/package/readme_examples_test.sh): GNU parallel
  parallel
)
case "${1:-}" in
  "") ;;
  --test) packages+=("${test_packages[@]}") ;;
  # hyperfine, valgrind: bench/analyze_startup.sh; the benchmarks build the release preset (tests too)
  --bench) packages+=("${test_packages[@]}" python3-matplotlib time hyperfine valgrind) ;;
  *) echo "install-deps.sh: unknown option \"$1\" (none: build and run; --test: and the tests; --bench: and the benchmarks)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "rotviz: installing missing Debian packages: ${missing[*]}" >&2
sudo=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "rotviz: need root or sudo to install ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
