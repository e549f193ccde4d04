#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Set-up, build and the whole test suite (what CI runs):
#   1. the release build and every test;
#   2. every test again under AddressSanitizer + UndefinedBehaviorSanitizer (preset asan: clang,
#      assertions on, LeakSanitizer with tests/lsan.supp for Mesa's own never-freed state), except
#      the slow end-to-end tests (labels e2e, latex, package: a browser, pdflatex, package installs,
#      nested builds), which drive other programs and so gain nothing from instrumenting rotviz;
#   3. every libFuzzer target of fuzz/ as a fixed search (seed 1, 20 000 inputs, at most 45 s;
#      scripts/fuzz.sh), built in that same asan build.
# Any test failure, sanitizer report, leak or fuzz finding fails it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --test  # the test suite's packages besides the build's (build.sh checks again)
bash scripts/build.sh release
ctest --preset release -j "$(nproc)"

bash scripts/build.sh asan
ctest --preset asan -j "$(nproc)" --label-exclude '^(e2e|latex|package)$'
ROTVIZ_FUZZ_PRESET=asan ROTVIZ_FUZZ_SEED=1 ROTVIZ_FUZZ_RUNS=20000 bash scripts/fuzz.sh 45
