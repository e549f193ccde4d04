#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets of fuzz/ (preset fuzz: clang, ASan + UBSan) and runs each for a
# bounded time, starting from its seed corpus fuzz/corpus/<target>/. Fails on any crash, uncaught
# exception, sanitizer report, leak, timeout or out-of-memory; the input that caused it is kept in
# build/<preset>/fuzz-work/<target>/artifacts/ (reproduce: build/<preset>/fuzz/<target> FILE).
#
#   bash scripts/fuzz.sh              # 60 s a target (CI runs 45 s)
#   bash scripts/fuzz.sh 3600         # an hour a target
#   bash scripts/fuzz.sh 600 fuzz_scene fuzz_png
#
# The corpus a run grows goes to build/<preset>/fuzz-work/<target>/corpus/, never into the
# repository's seeds. ROTVIZ_FUZZ_PRESET picks another build that has the targets;
# ROTVIZ_FUZZ_JOBS how many targets run at once (default: the number of cores).
# ROTVIZ_FUZZ_SEED and ROTVIZ_FUZZ_RUNS make a run a fixed search (libFuzzer's -seed, -runs; the
# seconds still cap it): CI uses them so that its verdict does not depend on luck or speed.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: seconds-per-target must be a positive integer, got \"$seconds\"" >&2; exit 2; }
preset=${ROTVIZ_FUZZ_PRESET:-fuzz}
jobs=${ROTVIZ_FUZZ_JOBS:-$(nproc)}
fixed=()
[[ -n ${ROTVIZ_FUZZ_SEED:-} ]] && fixed+=(-seed="$ROTVIZ_FUZZ_SEED")
[[ -n ${ROTVIZ_FUZZ_RUNS:-} ]] && fixed+=(-runs="$ROTVIZ_FUZZ_RUNS")

bash scripts/build.sh "$preset"
bin=build/$preset/fuzz
work=build/$preset/fuzz-work
targets=("$@")
if [[ ${#targets[@]} -eq 0 ]]; then
  for dir in fuzz/corpus/*/; do targets+=("$(basename "$dir")"); done
fi
for t in "${targets[@]}"; do
  [[ -x "$bin/$t" ]] || { echo "fuzz.sh: no fuzz target $t in $bin" >&2; exit 2; }
done

export ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0

# One target: returns non-zero on any finding. libFuzzer exits non-zero on a crash, a leak, a
# timeout (-timeout s for one input) and an out-of-memory (-rss_limit_mb); a sanitizer SUMMARY in
# the log fails the run too, whatever the exit code.
run_one() {
  local t=$1 dir=$work/$1
  mkdir -p "$dir/corpus" "$dir/artifacts"
  local status=0
  local seeds=("fuzz/corpus/$t")
  [[ $t == fuzz_scene ]] && seeds+=(assets/scenes)  # the shipped scenes as they are today
  # Inputs up to 256 KiB (libFuzzer's default is 4 KiB): long enough for the nesting, long lines
  # and large faces found before; the harnesses reject longer ones. Fonts: up to 1 MiB, seeded
  # with truncated and offset-corrupted copies of the installed fonts (never committed).
  local max_len=262144
  if [[ $t == fuzz_font ]]; then
    max_len=1048576
    python3 fuzz/make_font_seeds.py "$dir/seeds" >/dev/null
    seeds+=("$dir/seeds")
  fi
  "$bin/$t" "${fixed[@]}" -max_len="$max_len" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -detect_leaks=1 \
    -print_final_stats=1 -artifact_prefix="$dir/artifacts/" "$dir/corpus" "${seeds[@]}" \
    >"$dir/log" 2>&1 || status=$?
  if [[ $status -ne 0 ]] || grep -q -e '^SUMMARY: ' -e 'runtime error:' "$dir/log"; then
    echo "fuzz.sh: $t FAILED (exit $status); the end of $dir/log:" >&2
    tail -n 60 "$dir/log" >&2
    ls "$dir/artifacts" >&2
    return 1
  fi
  local runs
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$dir/log" | grep -o '[0-9]*$' || echo "?")
  echo "fuzz.sh: $t ok ($runs inputs in ${seconds} s, corpus $(ls "$dir/corpus" | wc -l) + $(ls "fuzz/corpus/$t" | wc -l) seeds)"
}

echo "fuzz.sh: ${#targets[@]} targets, ${seconds} s each, $jobs at a time"
failed=0
pids=()
names=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  names+=("$t")
  if [[ ${#pids[@]} -ge $jobs ]]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
    names=("${names[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || failed=1; done
[[ $failed -eq 0 ]] || { echo "fuzz.sh: findings above" >&2; exit 1; }
echo "fuzz.sh: no findings"
