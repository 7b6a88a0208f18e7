#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Reliability runs (called by run-tests.sh): model, compute, analysis and the command line under
# AddressSanitizer + UBSan; the parallel feasibility, bound, offline and online searches under
# ThreadSanitizer; every libFuzzer target, first on the inputs of tests/fuzz/regressions/ (each
# must pass again), then for a bounded time each. Any finding fails the run.
#
# Build folders: $CABLECELL_SANITIZER_BUILD_DIR/{asan,tsan,fuzz} (default build/, as the presets).
# CABLECELL_SANITIZER_STAGES picks the stages (default "asan tsan fuzz").
# CABLECELL_FUZZ_SECONDS sets the time of each fuzzer (default 30; the cell loader gets twice
# that: every command starts from it).
#
# Each stage prints its time ("-- STAGE: N s"). A fresh clone on a 2-core x86-64 machine with
# nothing else running (`CI=true bash .ci/run`): 1301 s in all, about 22 minutes:
#   ASan + UBSan build of model, compute, CLI and their tests   652 s
#   ASan + UBSan tests (315)                                     218 s
#   TSan build 124 s, TSan tests (12) 15 s
#   libFuzzer build 167 s, fuzzing 125 s (2 x 60 s: 271 000 and 454 000 runs, no finding)
# Since then, with other builds running on the same 2 cores: TSan tests (20, online added) 42 s;
# libFuzzer replay 2 s, fuzzing 220 s (60 s + 5 x 30 s: 222 000, 381 000, 18 000, 23 000, 14 000
# and 6 700 runs, no finding); the libFuzzer build now instruments the libraries for coverage.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
jobs=$(nproc 2>/dev/null || echo 2)
fuzz_seconds=${CABLECELL_FUZZ_SECONDS:-30}
stages=" ${CABLECELL_SANITIZER_STAGES:-asan tsan fuzz} "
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
wanted() { [[ $stages == *" $1 "* ]]; }

if wanted asan; then
  stage "AddressSanitizer + UBSan build: model, compute, analysis, command line"
  cmake --preset asan -B "$asan_dir" >/dev/null
  cmake --build "$asan_dir" -j"$jobs"
  stage "AddressSanitizer + UBSan tests"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir "$asan_dir" -j"$jobs" --timeout 900 --output-on-failure
fi

if wanted tsan; then
  # The TSan build runs the parallel loops on std::threads (compute/src/parallel_for.hpp): TSan
  # cannot see into Debian's uninstrumented libtbb and would report races in every TBB loop.
  # ParallelForDeathTest checks that a race in a loop body is still reported. The offline optimum
  # is tested in bounds_test.cpp (after the box it lies in), online reconfiguration in online_test.cpp.
  # The designer's job runner is built with its document against Debian's Qt (tests/CMakeLists.txt).
  stage "ThreadSanitizer build: parallel feasibility and its maps, bounds, offline and trajectory optima, online reconfiguration, job runner"
  cmake --preset tsan -B "$tsan_dir" >/dev/null
  cmake --build "$tsan_dir" -j"$jobs" --target compute_feasibility_test compute_feasibility_map_test \
    compute_bounds_test compute_online_test compute_trajectory_optimum_test compute_parallel_for_test \
    widgets_job_runner_test
  stage "ThreadSanitizer tests"
  TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1" QT_QPA_PLATFORM=offscreen \
    ctest --test-dir "$tsan_dir" -R 'compute\.(Feasibility|Bounds|Online|TrajectoryOptimum|ParallelFor)|widgets\.JobRunner' \
    --timeout 900 --output-on-failure
fi

if wanted fuzz; then
  stage "libFuzzer build"
  cmake --preset fuzz -B "$fuzz_dir" >/dev/null
  cmake --build "$fuzz_dir" -j"$jobs" --target fuzzers

  stage "libFuzzer: seeds and regression replay"
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  # name, seconds, max_len. The loader's max_len leaves room for 60 000 nested brackets.
  fuzzers=(
    "cell_loader_fuzzer $((2 * fuzz_seconds)) 262144"
    "cli_arguments_fuzzer $fuzz_seconds 65536"
    "mesh_reader_fuzzer $fuzz_seconds 65536"
    "controller_config_fuzzer $fuzz_seconds 65536"
    "trajectory_fuzzer $fuzz_seconds 4096"
    "command_fuzzer $fuzz_seconds 65536"
  )
  corpus=$work/corpus
  generated=$work/regressions
  for entry in "${fuzzers[@]}"; do mkdir -p "$corpus/${entry%% *}" "$generated/${entry%% *}"; done
  seeds=tests/fuzz/seeds
  # Cells: the bundled ones, the fuzz seeds (meshes, a performance set small enough for bounds)
  # and every bad input of the tests (tests/data/bad).
  cp resources/cells/*.json "$seeds"/cells/*.json tests/data/bad/* "$corpus/cell_loader_fuzzer/"
  # Argument vectors: the command's index, then NUL-separated arguments.
  printf '\x03--r\x001,2,3,4\x00--pose\x000,0,1,0,0,0' >"$corpus/cli_arguments_fuzzer/tensions"
  printf '\x00paper.json\x00--json' >"$corpus/cli_arguments_fuzzer/validate"
  # Meshes: the byte that picks the extension (even: .stl, odd: .obj), then the file.
  for file in tests/data/meshes/* tests/data/bad/corrupt-mesh.stl; do
    case $file in *.obj) pick='\x01' ;; *) pick='\x00' ;; esac
    { printf '%b' "$pick"; cat "$file"; } >"$corpus/mesh_reader_fuzzer/$(basename "$file")"
  done
  cp "$seeds"/mesh_reader/* "$corpus/mesh_reader_fuzzer/"
  cp "$seeds"/controller_config/* "$corpus/controller_config_fuzzer/"
  cp "$seeds"/trajectory/* "$corpus/trajectory_fuzzer/"
  # Commands: the flags byte (tests/fuzz/command_fuzzer.cpp), then the cell. 00: text, the cell's
  # cable model and configuration; 27: JSON, catenary, --r at the initial values; e1: JSON, --r at
  # the upper limits, tensions at the performance set's lowest corner.
  for file in resources/cells/*.json "$seeds"/cells/*.json tests/data/bad/corrupt-mesh.json \
    tests/data/bad/missing-field.json; do
    for flags in 00 27 e1; do
      { printf '%b' "\\x$flags"; cat "$file"; } >"$corpus/command_fuzzer/$(basename "$file" .json)-$flags"
    done
  done
  # Regression inputs too large to keep in the repository.
  { head -c 60000 /dev/zero | tr '\0' '['; head -c 60000 /dev/zero | tr '\0' ']'; } \
    >"$generated/cell_loader_fuzzer/nested-60000-arrays.json"

  for entry in "${fuzzers[@]}"; do
    name=${entry%% *}
    inputs=()
    for file in "tests/fuzz/regressions/$name"/* "$generated/$name"/*; do
      if [ -f "$file" ]; then inputs+=("$file"); fi
    done
    if [ ${#inputs[@]} -eq 0 ]; then
      echo "$name: no regression inputs in tests/fuzz/regressions/$name" >&2
      exit 1
    fi
    log=$work/$name-replay.log
    if ! "$fuzz_dir/tests/fuzz/$name" -rss_limit_mb=4096 -timeout=30 -artifact_prefix="$work/" \
      "${inputs[@]}" >"$log" 2>&1; then
      tail -n 60 "$log"
      echo "$name: a regression input fails again (report above)" >&2
      exit 1
    fi
    echo "$name: ${#inputs[@]} regression inputs pass"
    # They reach the corners that once failed: fuzzing starts from them too.
    cp "${inputs[@]}" "$corpus/$name/"
  done

  stage "libFuzzer: ${#fuzzers[@]} fuzzers ($((2 * fuzz_seconds)) s for the cell loader, ${fuzz_seconds} s each other)"
  for entry in "${fuzzers[@]}"; do
    read -r name seconds max_len <<<"$entry"
    log=$work/$name.log
    if ! "$fuzz_dir/tests/fuzz/$name" -max_total_time="$seconds" -max_len="$max_len" -rss_limit_mb=4096 \
      -timeout=30 -artifact_prefix="$fuzz_dir/$name-" "$corpus/$name" >"$log" 2>&1; then
      tail -n 60 "$log"
      echo "$name: finding (report above); the input is saved as $fuzz_dir/$name-*" >&2
      exit 1
    fi
    # "#271000 DONE cov: ... ft: ... corp: ... exec/s: ... rss: ...": runs and coverage.
    echo "$name: $(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -n 1)"
  done
fi
stage "done"
echo "sanitizers and fuzzers: no findings"
