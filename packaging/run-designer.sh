#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The main job (README): installs what is missing, builds, and opens the designer on the bundled
# paper cell. Without a display it runs the headless paper report instead and says how to get
# the window.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
bash packaging/install-deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake --preset release >/dev/null
cmake --build --preset release -j"$jobs" --target cablecell
bin="$top/build/release/app/cablecell"

if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec "$bin"
fi
echo "No display: running the headless paper report instead."
echo "(For the window: run this script from a desktop session, or with X forwarding, or"
echo " under Xvfb: xvfb-run -a $bin)"
out="$top/build/paper-report"
"$bin" report --example paper-2014 --out "$out"
