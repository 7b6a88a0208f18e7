#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The test command (README, .ci/run): installs what is missing, builds everything with warnings
# as errors, and runs every test; render tests run under Xvfb because a QOpenGLWidget needs a
# real GL context.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
bash packaging/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)

# Sanitizers and fuzzers first, so that ctest's summary of the main suite closes the output.
# On in CI (.ci/run sets CI), where they take about half of the hour; elsewhere on request
# (CABLECELL_SANITIZERS=1), and CABLECELL_SANITIZERS=0 turns them off in CI too.
if [ "${CABLECELL_SANITIZERS:-${CI:+1}}" = 1 ]; then
  bash packaging/run-sanitizers.sh
fi

echo "== configure and build (preset ci)"
cmake --preset ci
cmake --build --preset ci -j"$jobs"

echo "== package: build the .deb, install it into a temporary root, run it there"
bash packaging/test-package.sh build/ci

echo "== tests (ctest under Xvfb)"
# One ctest run, so its closing line counts every test.
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --preset ci -j"$jobs" --timeout 600
