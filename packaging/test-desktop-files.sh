#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The desktop integration, checked as a desktop would use it: the desktop entry and the AppStream
# metainfo pass their validators, both name the cell MIME type the MIME XML defines, and with the
# XML and the entry installed into a temporary XDG_DATA_HOME a cell saved by `cablecell` resolves
# to that type (gio), as does a cell without the extension (the magic), while a controller
# config.json and a report do not; the desktop entry is registered for the type.
# Usage: test-desktop-files.sh MIME_XML DESKTOP_FILE METAINFO_FILE CABLECELL
# (ctest passes the files in packaging/linux/, packaging/test-package.sh the installed ones.)
set -euo pipefail
if [ $# -ne 4 ]; then
  echo "usage: $0 MIME_XML DESKTOP_FILE METAINFO_FILE CABLECELL" >&2
  exit 2
fi
mime_xml=$1 desktop=$2 metainfo=$3 cablecell=$(realpath "$4")
type=application/x-cablecell+json
fail() { echo "test-desktop-files: $*" >&2; exit 1; }

for tool in desktop-file-validate update-desktop-database appstreamcli update-mime-database gio; do
  command -v "$tool" >/dev/null || fail "$tool is missing (packaging/debian-packages.txt)"
done

desktop-file-validate "$desktop" || fail "$desktop does not validate"
appstreamcli validate --no-net --pedantic "$metainfo" || fail "$metainfo does not validate"

grep -q "<mime-type type=\"$type\">" "$mime_xml" || fail "$mime_xml does not define $type"
mime_types=$(sed -n 's/^MimeType=//p' "$desktop")
# Whole outputs into variables before grep -q: with pipefail, a writer cut off by grep's early
# exit would fail the pipe.
listed=$(tr ';' '\n' <<<"$mime_types")
grep -qx "$type" <<<"$listed" || fail "$desktop: MimeType=$mime_types does not list $type"
grep -q "<mediatype>$type</mediatype>" "$metainfo" || fail "$metainfo does not provide $type"
grep -q "<launchable type=\"desktop-id\">$(basename "$desktop")</launchable>" "$metainfo" ||
  fail "$metainfo does not launch $(basename "$desktop")"

home=$(mktemp -d)
trap 'rm -rf "$home"' EXIT
mkdir -p "$home/data/mime/packages" "$home/data/applications" "$home/config" "$home/bin" "$home/cells"
cp "$mime_xml" "$home/data/mime/packages/cablecell.xml"
cp "$desktop" "$home/data/applications/"
# Only the temporary folder and the system's types: nothing of the user's own.
export XDG_DATA_HOME=$home/data XDG_CONFIG_HOME=$home/config XDG_DATA_DIRS=/usr/share
update-mime-database "$home/data/mime"
update-desktop-database "$home/data/applications"
# gio registers an entry only when its program is on PATH.
ln -s "$cablecell" "$home/bin/cablecell"
export PATH=$home/bin:$PATH

content_type() { gio info -a standard::content-type "$1" | sed -n 's/^ *standard::content-type: //p'; }
expect_type() {
  local got
  got=$(content_type "$1")
  [ "$got" = "$2" ] || fail "$(basename "$1") resolves to '$got', expected $2"
  echo "test-desktop-files: $(basename "$1"): $got"
}

cablecell example paper-2014 -o "$home/cells/paper-2014.cablecell.json" >/dev/null
expect_type "$home/cells/paper-2014.cablecell.json" "$type"
# Without the extension the content decides, whatever the spacing and the key order.
cp "$home/cells/paper-2014.cablecell.json" "$home/cells/paper-2014"
expect_type "$home/cells/paper-2014" "$type"
printf '{"version":1,\n\t"format" :"cablecell", "id": "x"}\n' >"$home/cells/compact"
expect_type "$home/cells/compact" "$type"
# The other files Cablecell writes are not cells.
printf '{\n  "format": "cablecell-controller-config",\n  "version": 1\n}\n' >"$home/cells/config"
[ "$(content_type "$home/cells/config")" != "$type" ] || fail "a controller config resolves to $type"
printf '{\n  "format": "cablecell-report",\n  "generator": "cablecell 0.1.0"\n}\n' >"$home/cells/report"
[ "$(content_type "$home/cells/report")" != "$type" ] || fail "a report resolves to $type"

handlers=$(gio mime "$type")
grep -q "$(basename "$desktop")" <<<"$handlers" || fail "$(basename "$desktop") is not registered for $type"
echo "test-desktop-files: $type: the glob, the magic and $(basename "$desktop") work"
