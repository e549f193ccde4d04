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
  # render: off-screen GL, maths, overlay, images, fonts
  libosmesa6-dev libglm-dev libimgui-dev libstb-dev libdeflate-dev zlib1g-dev fonts-dejavu-core libtinyobjloader-dev
  # app: command line, scene files, JSON
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  # `rotviz explore`'s web server: cpp-httplib (its pkg-config Cflags turn on TLS, zlib and brotli, whose headers it includes)
  libcpp-httplib-dev libssl-dev libbrotli-dev
  # `rotviz explore`'s browser test (tests/explorer/): headless Chromium driven over the DevTools protocol from Python
  chromium python3-websocket
  # tests and benchmarks; ffmpeg: `rotviz animate --video` and its test
  libgtest-dev libgmock-dev libbenchmark-dev libpng-dev ffmpeg
  # the sanitizer and fuzz builds (presets asan, fuzz): clang, its ASan/UBSan/libFuzzer runtimes
  # (libclang-rt-14-dev is only a Recommends of clang) and llvm-symbolizer for readable reports
  clang libclang-rt-14-dev llvm
)
[[ "${1:-}" == "--bench" ]] && packages+=(python3-matplotlib time)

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
