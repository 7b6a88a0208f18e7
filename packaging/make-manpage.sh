#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the cablecell(1) man page from the program's own --help texts, so the two never differ.
# Usage: make-manpage.sh CABLECELL_BINARY OUTPUT.1
set -euo pipefail
bin=$1
out=$2
version=$("$bin" --version | awk '{print $2}')
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
escape() { sed -e 's/\\/\\e/g' -e 's/^\./\\\&./' -e "s/^'/\\\\\&'/"; }
{
  echo ".TH CABLECELL 1 \"\" \"cablecell $version\" \"User Commands\""
  echo ".SH NAME"
  echo "cablecell \\- design and analyse reconfigurable suspended cable-driven parallel robot cells"
  echo ".SH SYNOPSIS"
  echo ".B cablecell"
  echo "[\\fICOMMAND\\fR] [\\fIARGS\\fR...]"
  echo ".SH DESCRIPTION"
  echo ".nf"
  "$bin" --help | escape
  echo ".fi"
  echo ".SH COMMANDS"
  for command in $("$bin" --help | awk '/^Commands:/{f=1; next} /^$/{f=0} f && /^  [a-z]/ {print $1}'); do
    echo ".SS $command"
    echo ".nf"
    "$bin" "$command" --help | escape
    echo ".fi"
  done
  echo ".SH EXIT STATUS"
  echo "0 success, 1 the analysis says infeasible, 2 bad input or usage."
  echo ".SH SEE ALSO"
  echo "The user guide and file format in /usr/share/doc/cablecell."
} > "$tmp"
mv "$tmp" "$out"
