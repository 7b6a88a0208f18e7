#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the .deb from a configured build folder, unpacks it into a temporary root and runs the
# installed program there: --version, and the paper report on the installed example cell; the
# installed desktop entry, metainfo and MIME type are checked as a desktop uses them.
# Usage: test-package.sh BUILD_DIR
set -euo pipefail
build=$1
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
(cd "$build" && cpack -G DEB >/dev/null)
deb=$(ls -t "$build"/cablecell_*.deb | head -n 1)
echo "package: $(basename "$deb")"
dpkg-deb --info "$deb" | grep -E '^ (Package|Version|Depends):' || true
dpkg-deb -x "$deb" "$root"
bin="$root/usr/bin/cablecell"
test -x "$bin"
for f in usr/share/applications/cablecell.desktop usr/share/icons/hicolor/scalable/apps/cablecell.svg \
         usr/share/mime/packages/cablecell.xml usr/share/man/man1/cablecell.1.gz \
         usr/share/metainfo/invalid.example.cablecell.metainfo.xml \
         usr/share/cablecell/cells/paper-2014.cablecell.json usr/share/doc/cablecell/copyright \
         usr/share/doc/cablecell/user-guide.md usr/share/doc/cablecell/schema/cell.schema.json \
         usr/share/doc/cablecell/schema/config.schema.json usr/share/bash-completion/completions/cablecell \
         usr/share/zsh/vendor-completions/_cablecell; do
  test -s "$root/$f" || { echo "test-package: $f missing from the package" >&2; exit 1; }
done
# Every picture the installed guide links to is installed beside it.
for image in $(grep -oh 'images/[A-Za-z0-9_.-]*' "$root"/usr/share/doc/cablecell/*.md | sort -u); do
  test -s "$root/usr/share/doc/cablecell/$image" || { echo "test-package: docs link to $image, which is not installed" >&2; exit 1; }
done
grep -q "GPL-3.0-or-later" "$root/usr/share/doc/cablecell/copyright"
# Debian's policy checks: no error and no warning.
lintian --fail-on error,warning "$deb"
"$bin" --version
"$bin" validate "$root/usr/share/cablecell/cells/paper-2014.cablecell.json"
"$bin" report "$root/usr/share/cablecell/cells/paper-2014.cablecell.json" --out "$root/report" > "$root/report.txt"
grep -q "OffM" "$root/report.txt" || { echo "test-package: the installed report printed no energies" >&2; cat "$root/report.txt"; exit 1; }
bash "$(dirname "${BASH_SOURCE[0]}")/test-desktop-files.sh" "$root/usr/share/mime/packages/cablecell.xml" \
  "$root/usr/share/applications/cablecell.desktop" \
  "$root/usr/share/metainfo/invalid.example.cablecell.metainfo.xml" "$bin"
echo "test-package: the installed cablecell works"
