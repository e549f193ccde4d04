#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# rotviz_add_golden_test (cmake/RotvizGolden.cmake) in an external CMake project: the example
# project examples/golden-ci/CMakeLists.txt, configured on its own, its ctest tests passing on
# fresh goldens and failing, by name, after a scene changes. rotviz is installed into a temporary
# prefix first; when that prefix holds rotviz's CMake package (rotvizConfig.cmake, from the
# install rules of the package work) the project finds the module through it, otherwise through
# -DCMAKE_MODULE_PATH=<source>/cmake (said in the output).
#   cmake_helper_test.sh ROTVIZ_BINARY SOURCE_DIR BUILD_DIR CMAKE CTEST
set -euo pipefail
rotviz_bin=$1 src=$2 build=$3 cmake=$4 ctest=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "cmake_helper_test: $*" >&2; exit 1; }
"$cmake" --install "$build" --prefix "$work/prefix" > "$work/install.log" 2>&1 || fail "install failed: $(tail -3 "$work/install.log")"
config=$(find "$work/prefix" \( -name 'rotvizConfig.cmake' -o -name 'rotviz-config.cmake' \) 2>/dev/null | head -1 || true)
if [[ -n "$config" && -f "$(dirname "$config")/RotvizGolden.cmake" ]]; then
  echo "cmake_helper_test: using the installed package $config"
  find_args=(-DCMAKE_PREFIX_PATH="$work/prefix")
  export PATH="$work/prefix/bin:$PATH"
else
  echo "cmake_helper_test: no installed rotviz CMake package with RotvizGolden.cmake; using -DCMAKE_MODULE_PATH=$src/cmake"
  find_args=(-DCMAKE_MODULE_PATH="$src/cmake" -DROTVIZ_EXECUTABLE="$rotviz_bin")
fi
cp -r "$src/examples/golden-ci" "$work/proj"
cd "$work/proj"
"$rotviz_bin" golden update scenes/*.toml --goldens goldens -q > /dev/null
"$cmake" -S . -B build "${find_args[@]}" > configure.log 2>&1 || fail "configure failed: $(cat configure.log)"
"$ctest" --test-dir build --output-on-failure > ctest.log 2>&1 || fail "fresh goldens failed: $(cat ctest.log)"
grep -q '100% tests passed, 0 tests failed out of 2' ctest.log || fail "expected 2 passing tests: $(cat ctest.log)"
"$ctest" --test-dir build -N -L golden | grep -q 'Total Tests: 2' || fail "the tests are not labelled golden"

sed -i 's/^frames = 4$/frames = 5/' scenes/quarter_turn.toml
if "$ctest" --test-dir build --output-on-failure > ctest.log 2>&1; then fail "a changed scene passed: $(cat ctest.log)"; fi
grep -q '1 tests failed out of 2' ctest.log || fail "expected one failure: $(cat ctest.log)"
grep -q 'quarter_turn (Failed)' ctest.log || fail "the failing test is not named: $(cat ctest.log)"
grep -q 'FAILED scene quarter_turn' ctest.log || fail "rotviz's line is not in ctest's output: $(cat ctest.log)"

# Bad arguments are a configure error naming the test.
mkdir bad && printf 'cmake_minimum_required(VERSION 3.25)\nproject(p NONE)\nfind_package(rotviz QUIET)\nif(NOT COMMAND rotviz_add_golden_test)\n  include(RotvizGolden)\nendif()\nrotviz_add_golden_test(t SCENE nowhere.toml GOLDEN g)\n' > bad/CMakeLists.txt
if "$cmake" -S bad -B bad/build "${find_args[@]}" > bad.log 2>&1; then fail "a missing scene configured"; fi
[[ "$(tr -s ' \n' ' ' < bad.log)" == *"rotviz_add_golden_test(t): SCENE $PWD/bad/nowhere.toml does not exist"* ]] || fail "$(cat bad.log)"
echo "cmake_helper_test: passed"
