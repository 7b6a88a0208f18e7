#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The build options a packager switches (docs/packaging.md): without the tests and the benchmarks
# the build configures with GoogleTest, Google Benchmark and valijson out of reach and has no
# test or benchmark target; the benchmarks build without the tests. Configures only (headless,
# so that Qt and VTK are not needed either), in temporary folders.
# Usage: test-build-options.sh SOURCE_DIR
set -euo pipefail
source_dir=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "test-build-options: $*" >&2; exit 1; }

# configure NAME OPTIONS...: configures into $work/NAME and lists its targets into $work/NAME.targets.
configure() {
  local name=$1
  shift
  cmake -S "$source_dir" -B "$work/$name" -G Ninja -DCABLECELL_GUI=OFF "$@" >"$work/$name.log" 2>&1 ||
    { cat "$work/$name.log" >&2; fail "$name: configuring failed"; }
  cmake --build "$work/$name" --target help >"$work/$name.targets"
}

# Neither: GoogleTest and Google Benchmark must not even be looked for, nor valijson.
configure neither -DCABLECELL_TESTS=OFF -DCABLECELL_BENCHMARKS=OFF \
  -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON -DCMAKE_DISABLE_FIND_PACKAGE_benchmark=ON \
  -DVALIJSON_INCLUDE_DIR=VALIJSON_INCLUDE_DIR-NOTFOUND
grep -q '^cablecell: ' "$work/neither.targets" || fail "neither: no cablecell target"
! grep -q '_test: \|_benchmark: ' "$work/neither.targets" || fail "neither: test or benchmark targets exist"
[ ! -e "$work/neither/CTestTestfile.cmake" ] || fail "neither: ctest has tests"
echo "test-build-options: CABLECELL_TESTS=OFF CABLECELL_BENCHMARKS=OFF configures without GoogleTest, Google Benchmark and valijson"

# Benchmarks without the tests.
configure benchmarks -DCABLECELL_TESTS=OFF -DCABLECELL_BENCHMARKS=ON -DCMAKE_DISABLE_FIND_PACKAGE_GTest=ON
grep -q '^tension_distribution_benchmark: ' "$work/benchmarks.targets" || fail "benchmarks: no benchmark target"
! grep -q '_test: ' "$work/benchmarks.targets" || fail "benchmarks: test targets exist"
echo "test-build-options: CABLECELL_TESTS=OFF CABLECELL_BENCHMARKS=ON builds the benchmarks without GoogleTest"
