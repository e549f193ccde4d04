#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs what is missing, then configures and builds one CMake preset (default: release), or
# only the given targets of it:
#   build.sh [PRESET [TARGET…]]
# The `user` preset (no tests, benchmarks or fuzzers) needs the build-and-run packages only;
# every other preset builds the tests too and installs their packages (install-deps.sh --test).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
shift || true
if [[ $preset == user ]]; then bash scripts/install-deps.sh; else bash scripts/install-deps.sh --test; fi
cmake --preset "$preset" >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build --preset "$preset" "${targets[@]}"
