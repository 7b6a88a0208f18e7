#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Every source file of the repository names its licence in an SPDX line near its top.

  python3 packaging/licence-headers.py          lists the files without one (exit 1 if any)
  python3 packaging/licence-headers.py --add    adds the line where it is missing
"""
import subprocess
import sys
from pathlib import Path

IDENTIFIER = "SPDX-License-Identifier: GPL-3.0-or-later"
COMMENT = {".cpp": "//", ".hpp": "//", ".h": "//", ".cmake": "#", ".sh": "#", ".py": "#", ".txt": "#"}
NAMED = {".ci/run": "#"}


def sources(top):
    try:
        listed = subprocess.run(["git", "-C", str(top), "ls-files"], capture_output=True, text=True, check=True)
        names = listed.stdout.splitlines()
    except (OSError, subprocess.CalledProcessError):
        names = [str(p.relative_to(top)) for p in top.rglob("*") if p.is_file() and "build" not in p.parts]
    for name in names:
        path = Path(name)
        if path.parts and path.parts[0] in ("build", "resources") or "data" in path.parts:
            continue
        if "seeds" in path.parts or "regressions" in path.parts:
            continue
        comment = NAMED.get(name) or COMMENT.get(path.suffix)
        if path.suffix == ".txt" and path.name != "CMakeLists.txt":
            continue
        if comment:
            yield top / path, comment


def has_identifier(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return any(IDENTIFIER in line for _, line in zip(range(5), f))


def add_identifier(path, comment):
    lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    at = 1 if lines and lines[0].startswith("#!") else 0
    lines.insert(at, f"{comment} {IDENTIFIER}\n")
    path.write_text("".join(lines), encoding="utf-8")


def main():
    top = Path(__file__).resolve().parent.parent
    missing = [(p, c) for p, c in sources(top) if not has_identifier(p)]
    if "--add" in sys.argv[1:]:
        for path, comment in missing:
            add_identifier(path, comment)
        print(f"added the SPDX line to {len(missing)} files")
        return 0
    for path, _ in missing:
        print(f"{path.relative_to(top)}: no '{IDENTIFIER}' line in its first five lines")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
