#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Makes docs/images/main-window.png: the designer with the paper cell and its computed bounds,
# under a virtual X server (Xvfb + Mesa), so anyone can rerun it on a machine without a screen.
# Usage: scripts/screenshot.sh [path/to/cablecell] (default: build/release/app/cablecell)
# CABLECELL_SCREENSHOT_JOB=feasibility shows the performance-set check instead of the bounds;
# CABLECELL_SCREENSHOT_JOB=trajectory the trajectory analysis, animation half way through
# (CABLECELL_SCREENSHOT_OUT=docs/images/animation.png to keep the default picture).
set -eu
here=$(cd "$(dirname "$0")/.." && pwd)
binary=${1:-"$here/build/release/app/cablecell"}
out=${CABLECELL_SCREENSHOT_OUT:-"$here/docs/images/main-window.png"}
if [ ! -x "$binary" ]; then
  echo "screenshot.sh: no cablecell at $binary (build with -DCABLECELL_GUI=ON, or pass the path)" >&2
  exit 2
fi
mkdir -p "$(dirname "$out")"
# A private settings folder: the window layout is the default one, not the user's.
settings=$(mktemp -d)
trap 'rm -rf "$settings"' EXIT
XDG_CONFIG_HOME="$settings" XDG_DATA_HOME="$settings" QT_QPA_PLATFORM=xcb CABLECELL_SCREENSHOT="$out" \
  CABLECELL_SCREENSHOT_JOB="${CABLECELL_SCREENSHOT_JOB:-bounds}" \
  xvfb-run -a -s "-screen 0 1920x1200x24" "$binary"
echo "wrote $out"
