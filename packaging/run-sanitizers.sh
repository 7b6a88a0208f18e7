#!/usr/bin/env bash
# Reliability runs (called by run-tests.sh): model, compute and the command line under
# AddressSanitizer + UBSan, the parallel feasibility and bound searches under ThreadSanitizer,
# and the libFuzzer targets for a bounded time each. Any finding fails the run.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
jobs=$(nproc 2>/dev/null || echo 2)
fuzz_seconds=${CABLECELL_FUZZ_SECONDS:-60}

echo "== AddressSanitizer + UBSan: model, compute, command line"
cmake --preset asan >/dev/null
cmake --build --preset asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --preset asan -j"$jobs" --timeout 900

echo "== ThreadSanitizer: parallel feasibility and bounds"
cmake --preset tsan >/dev/null
cmake --build --preset tsan -j"$jobs" --target compute_feasibility_test compute_bounds_test
TSAN_OPTIONS=halt_on_error=1 ctest --preset tsan -R 'compute\.(Feasibility|Bounds)' --timeout 900

echo "== libFuzzer: cell loader and argument parser (${fuzz_seconds} s each)"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$jobs"
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
mkdir -p "$corpus/loader" "$corpus/args"
cp resources/cells/*.json "$corpus/loader/"
if [ -d tests/data/bad ]; then cp tests/data/bad/* "$corpus/loader/" 2>/dev/null || true; fi
printf '\x02--r\x001,2,3,4\x00--pose\x000,0,1,0,0,0' > "$corpus/args/tensions"
printf '\x00paper.json\x00--json' > "$corpus/args/validate"
# Regression inputs that once crashed live in tests/fuzz/regressions/ and run every time.
for fuzzer in cell_loader_fuzzer:loader cli_arguments_fuzzer:args; do
  name=${fuzzer%%:*}; dir=${fuzzer##*:}
  if [ -d "tests/fuzz/regressions/$name" ]; then
    "build/fuzz/tests/fuzz/$name" "tests/fuzz/regressions/$name"/* >/dev/null
  fi
  "build/fuzz/tests/fuzz/$name" -max_total_time="$fuzz_seconds" -max_len=65536 -rss_limit_mb=4096 \
    -artifact_prefix="$top/build/fuzz/$name-" "$corpus/$dir" 2>&1 | tail -n 3
done
echo "sanitizers and fuzzers: no findings"
