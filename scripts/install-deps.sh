#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs the Debian 12 packages rotviz needs, only those that are missing (idempotent).
# Runs as root, or through sudo when it is available.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build pkg-config
  # core
  libeigen3-dev
  # render: off-screen GL (the EGL context — libegl-mesa0 is Mesa's EGL, llvmpipe included — and
  # the OSMesa one; either may be left out: CMake ROTVIZ_EGL, ROTVIZ_OSMESA), maths, overlay, images, fonts
  libegl-dev libegl-mesa0 libosmesa6-dev libglm-dev libimgui-dev libstb-dev libdeflate-dev zlib1g-dev fonts-dejavu-core libtinyobjloader-dev
  # app: command line, scene files, JSON
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  # vector figures (rotviz/render/vector): cairo writes PDF and EPS with embedded fonts
  libcairo2-dev
  # label typography (rotviz/render/figure/label_font.cpp): fontconfig finds the label font; STIX General is the default, Latin Modern an option
  libfontconfig-dev
  fonts-stix
  fonts-lmodern
  # vector figures' tests: pdftoppm/pdftotext/pdffonts/pdfinfo, qpdf --check, rsvg-convert, gs on EPS
  poppler-utils qpdf librsvg2-bin ghostscript
  # the --latex compile test (ctest -L latex): pdflatex + graphicx, and xcolor
  texlive-latex-base texlive-latex-recommended
  # `rotviz explore`'s web server: cpp-httplib (its pkg-config Cflags turn on TLS, zlib and brotli, whose headers it includes)
  libcpp-httplib-dev libbrotli-dev
  # `rotviz explore`'s browser test (tests/explorer/): headless Chromium driven over the DevTools protocol from Python
  chromium python3-websocket
  # app: SHA-256 of a golden hash library (rotviz/app/pixel_hash.cpp, OpenSSL's EVP)
  libssl-dev
  # tests and benchmarks; ffmpeg: `rotviz animate --video` and its test
  libgtest-dev libgmock-dev libbenchmark-dev libpng-dev ffmpeg
  # the Python module (python/, built when pybind11 is found) and its pytest suite (tests/python)
  pybind11-dev python3-dev python3-numpy python3-pytest
  # tests/golden_workflow: reads the golden report's HTML and JUnit XML back (html.parser, ElementTree)
  python3
  # the sanitizer and fuzz builds (presets asan, fuzz): clang, its ASan/UBSan/libFuzzer runtimes
  # (libclang-rt-14-dev is only a Recommends of clang) and llvm-symbolizer for readable reports
  clang libclang-rt-14-dev llvm
  # packaging (tests/package/): dpkg-shlibdeps for `cpack -G DEB` and its Depends
  dpkg-dev
  # packaging: groff checks the generated man page (tests/package/man_page_test.sh)
  groff-base
  # the README's examples (tests/package/readme_examples_test.sh): GNU parallel
  parallel
)
[[ "${1:-}" == "--bench" ]] && packages+=(python3-matplotlib time hyperfine valgrind)  # hyperfine, valgrind: bench/analyze_startup.sh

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
