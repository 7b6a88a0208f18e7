#!/usr/bin/env bash
# Reliability runs (called by run-tests.sh): model, compute and the command line under
# AddressSanitizer + UBSan, the parallel feasibility and bound searches under ThreadSanitizer,
# and the libFuzzer targets for a bounded time each. Any finding fails the run.
#
# Build folders: $CABLECELL_SANITIZER_BUILD_DIR/{asan,tsan,fuzz} (default build/, as the presets).
# CABLECELL_FUZZ_SECONDS sets the time of each fuzzer (default 60).
#
# Each stage prints its time ("-- STAGE: N s"). A fresh clone on a 2-core x86-64 machine with
# nothing else running (`CI=true bash .ci/run`): 1301 s in all, about 22 minutes:
#   ASan + UBSan build of model, compute, CLI and their tests   652 s
#   ASan + UBSan tests (315)                                     218 s
#   TSan build 124 s, TSan tests (12) 15 s
#   libFuzzer build 167 s, fuzzing 125 s (2 x 60 s: 271 000 and 454 000 runs, no finding)
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
jobs=$(nproc 2>/dev/null || echo 2)
fuzz_seconds=${CABLECELL_FUZZ_SECONDS:-60}
build_root=${CABLECELL_SANITIZER_BUILD_DIR:-$top/build}
asan_dir=$build_root/asan
tsan_dir=$build_root/tsan
fuzz_dir=$build_root/fuzz
stage_start=$SECONDS
stage() {
  if [ -n "${stage_name:-}" ]; then echo "-- $stage_name: $((SECONDS - stage_start)) s"; fi
  stage_name=$1
  stage_start=$SECONDS
  echo "== $1"
}

stage "AddressSanitizer + UBSan build: model, compute, command line"
cmake --preset asan -B "$asan_dir" >/dev/null
cmake --build "$asan_dir" -j"$jobs"
stage "AddressSanitizer + UBSan tests"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$asan_dir" -j"$jobs" --timeout 900 --output-on-failure

# The TSan build runs the parallel loops on std::threads (compute/.../parallel_for.hpp): TSan
# cannot see into Debian's uninstrumented libtbb and would report races in every TBB loop.
# ParallelForDeathTest checks that a race in a loop body is still reported.
stage "ThreadSanitizer build: parallel feasibility, bounds and offline optimum"
cmake --preset tsan -B "$tsan_dir" >/dev/null
cmake --build "$tsan_dir" -j"$jobs" --target compute_feasibility_test compute_bounds_test compute_parallel_for_test
stage "ThreadSanitizer tests"
TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1" \
  ctest --test-dir "$tsan_dir" -R 'compute\.(Feasibility|Bounds|ParallelFor)' --timeout 900 --output-on-failure

stage "libFuzzer build"
cmake --preset fuzz -B "$fuzz_dir" >/dev/null
cmake --build "$fuzz_dir" -j"$jobs"
stage "libFuzzer: cell loader and argument parser (${fuzz_seconds} s each)"
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
mkdir -p "$corpus/loader" "$corpus/args"
# Seeds: the bundled cells and every bad-input file of the tests (tests/data/bad).
cp resources/cells/*.json "$corpus/loader/"
cp tests/data/bad/* "$corpus/loader/"
printf '\x02--r\x001,2,3,4\x00--pose\x000,0,1,0,0,0' > "$corpus/args/tensions"
printf '\x00paper.json\x00--json' > "$corpus/args/validate"
# Regression inputs that once crashed live in tests/fuzz/regressions/ and run every time.
for fuzzer in cell_loader_fuzzer:loader cli_arguments_fuzzer:args; do
  name=${fuzzer%%:*}; dir=${fuzzer##*:}
  if [ -d "tests/fuzz/regressions/$name" ]; then
    "$fuzz_dir/tests/fuzz/$name" "tests/fuzz/regressions/$name"/* 2>&1 | tail -n 3
  fi
  # pipefail: a finding (non-zero exit) fails the run; the last lines say what was found.
  "$fuzz_dir/tests/fuzz/$name" -max_total_time="$fuzz_seconds" -max_len=65536 -rss_limit_mb=4096 \
    -timeout=30 -artifact_prefix="$fuzz_dir/$name-" "$corpus/$dir" 2>&1 | tail -n 3
done
stage "done"
echo "sanitizers and fuzzers: no findings"
