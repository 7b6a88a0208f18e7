#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A robustness campaign against the `cablecell` command line, as an adversary or a careless user
would run it: every field of the paper cell replaced by hostile values, broken and special files
as input, hostile output targets, kills and full disks during writes, hostile arguments.

Every run is classified:
  refused   exit 2 (bad input) with a message on standard error (or a JSON error with --json)
  accepted  exit 0 or 1, with output free of NaN and infinities
  crash     death by a signal, or an "internal error" message
  hang      no exit within the time limit
  unclear   a refusal without a message, or output holding NaN/inf
  data loss a file the program did not write changed or vanished, or a package left mixed
The campaign fails (exit 1) when any run is a crash, a hang, unclear or data loss.

  python3 tests/attack/run_attack.py build/ci/app/cablecell [--quick]   (docs/errors.md)
"""

import argparse
import hashlib
import json
import os
import random
import re
import resource
import signal
import stat
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

TIME_LIMIT = 60.0  # seconds per run: far above what any of these inputs needs
MEMORY_LIMIT = 4 << 30  # bytes of address space per run

NOT_A_NUMBER = re.compile(r'(?<![A-Za-z_"])-?(nan|inf|infinity)(?![A-Za-z_"])', re.IGNORECASE)
HOSTILE_NUMBERS = [0, -1, -0.0, 1e-300, -1e-300, 1e300, -1e300, 1.7976931348623157e308, 5e-324,
                   2147483648, -2147483649, 18446744073709551616, 1e15, 0.5, 123456789.123]
HOSTILE_OTHERS = [None, True, "", "1", "NaN", "\u001b]0;owned\u0007", "a,b\nc: [d]", [], {}, [1, 2, 3],
                  {"x": 1}, "\u00ff" * 300]


class Campaign:
    def __init__(self, binary, work):
        self.binary = str(Path(binary).resolve())
        self.work = Path(work)
        self.counts = Counter()
        self.findings = []
        self.inputs = 0

    # One run of the program, classified.
    def run(self, args, what, stdin=None, expect_refusal=False, fsize=None, timeout=TIME_LIMIT, cwd=None,
            check_numbers=True):
        self.inputs += 1

        def limits():
            resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
            if fsize is not None:
                resource.setrlimit(resource.RLIMIT_FSIZE, (fsize, fsize))
                signal.signal(signal.SIGXFSZ, signal.SIG_IGN)

        start = time.monotonic()
        try:
            p = subprocess.run([self.binary] + args, input=stdin, capture_output=True, timeout=timeout,
                               preexec_fn=limits, cwd=cwd or self.work)
        except subprocess.TimeoutExpired:
            return self.verdict("hang", what, f"no exit after {timeout} s")
        seconds = time.monotonic() - start
        out = p.stdout.decode("utf-8", "replace")
        err = p.stderr.decode("utf-8", "replace")
        if p.returncode < 0:
            return self.verdict("crash", what, f"signal {-p.returncode}: {err[-300:]}")
        if "internal error" in err or "terminate called" in err or "Sanitizer" in err:
            return self.verdict("crash", what, err[-300:])
        if "\x1b" in out or "\x1b" in err:
            return self.verdict("unclear", what, "a raw escape character reached the terminal")
        if p.returncode == 2:
            # validate lists the problems on standard output, the other commands on standard error.
            if not err.strip() and not out.strip():
                return self.verdict("unclear", what, "refused without a message")
            return self.verdict("refused", what, None, seconds)
        if p.returncode in (0, 1):
            # A number printed as nan or inf; a hostile string value shows up quoted, or is skipped.
            found = NOT_A_NUMBER.search(out) if check_numbers else None
            if found:
                return self.verdict("unclear", what, f"output holds '{found.group(0)}'")
            if expect_refusal:
                return self.verdict("unclear", what, f"accepted (exit {p.returncode}) what must be refused")
            return self.verdict("accepted", what, None, seconds)
        return self.verdict("unclear", what, f"exit {p.returncode}: {err[-300:]}")

    def verdict(self, kind, what, detail, seconds=None):
        self.counts[kind] += 1
        if kind not in ("refused", "accepted"):
            self.findings.append(f"{kind}: {what}: {detail}")
        return kind

    def data_loss(self, what, detail):
        self.counts["data loss"] += 1
        self.findings.append(f"data loss: {what}: {detail}")


def leaves(value, pointer=""):
    if isinstance(value, dict):
        for k, v in value.items():
            yield from leaves(v, f"{pointer}/{k}")
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from leaves(v, f"{pointer}/{i}")
    else:
        yield pointer


def parent_of(doc, pointer):
    """The container that holds the value at `pointer`, and that value's key or index in it."""
    parts = pointer.split("/")[1:]
    node = doc
    for p in parts[:-1]:
        node = node[int(p)] if isinstance(node, list) else node[p]
    return node, int(parts[-1]) if isinstance(node, list) else parts[-1]


def set_at(doc, pointer, value):
    node, key = parent_of(doc, pointer)
    node[key] = value


def delete_at(doc, pointer):
    node, key = parent_of(doc, pointer)
    del node[key]


def digest(folder):
    out = {}
    for root, _, files in os.walk(folder):
        for f in files:
            path = Path(root) / f
            if not path.is_file() or path.is_symlink():  # a FIFO would block the reader
                out[str(path.relative_to(folder))] = "special"
                continue
            try:
                out[str(path.relative_to(folder))] = hashlib.sha256(path.read_bytes()).hexdigest()
            except OSError:
                out[str(path)] = "unreadable"
    return out


def field_mutations(c, cell, quick, rng):
    """Every leaf of the cell replaced by each hostile value: validate, and for accepted values the
    quick analyses."""
    pointers = list(leaves(cell))
    values = HOSTILE_NUMBERS + HOSTILE_OTHERS
    accepted = []
    for pointer in pointers:
        for value in (rng.sample(values, 6) if quick else values):
            doc = json.loads(json.dumps(cell))
            set_at(doc, pointer, value)
            path = c.work / "mutated.json"
            path.write_text(json.dumps(doc))
            numbers = not isinstance(value, str)
            verdict = c.run(["validate", str(path), "--json"], f"validate {pointer} = {value!r}",
                            check_numbers=numbers)
            c.run(["info", str(path)], f"info {pointer} = {value!r}", check_numbers=numbers)
            if verdict == "accepted":
                accepted.append((pointer, value, doc))
    # Accepted values must also be taken by the analyses (or refused with a reason).
    rng.shuffle(accepted)
    for pointer, value, doc in accepted[: (20 if quick else 150)]:
        path = c.work / "accepted.json"
        path.write_text(json.dumps(doc))
        numbers = not isinstance(value, str)
        c.run(["tensions", str(path), "--json"], f"tensions {pointer} = {value!r}", check_numbers=numbers)
        c.run(["feasibility", str(path), "--json"], f"feasibility {pointer} = {value!r}", check_numbers=numbers)
    for pointer, value, doc in accepted[: (5 if quick else 40)]:
        path = c.work / "accepted.json"
        path.write_text(json.dumps(doc))
        c.run(["bounds", str(path), "--json"], f"bounds {pointer} = {value!r}", check_numbers=not isinstance(value, str))
    # Every field removed.
    for pointer in (rng.sample(pointers, 30) if quick else pointers):
        doc = json.loads(json.dumps(cell))
        delete_at(doc, pointer)
        path = c.work / "deleted.json"
        path.write_text(json.dumps(doc))
        c.run(["validate", str(path)], f"validate without {pointer}")


def broken_files(c, text):
    raw = text.encode()
    cases = {
        "empty": b"",
        "nul-after": raw + b"\0tail",
        "nul-inside": raw[:500] + b"\0" + raw[500:],
        "invalid-utf8": raw.replace(b'"paper-2014"', b'"pa\xff\xfeer"', 1),
        "nested-60000": b"[" * 60000 + b"]" * 60000,
        "nested-object-70": b'{"a":' * 70 + b"1" + b"}" * 70,
        "huge-string": b'{"format": "cablecell", "x": "' + b"a" * (20 << 20) + b'"}',
        "number-1e400": raw.replace(b'"mass": 2000', b'"mass": 1e400', 1),
        "number-digits": raw.replace(b'"mass": 2000', b'"mass": 2' + b"0" * 5000, 1),
        "duplicate-keys": raw.replace(b'{', b'{"format": "other", ', 1),
        "top-array": b"[" + raw + b"]",
        "binary": bytes(range(256)) * 40,
    }
    for cut in range(0, len(raw), max(1, len(raw) // 60)):
        cases[f"truncated-{cut}"] = raw[:cut]
    # A byte-order mark, as some editors write: the cell it precedes is read.
    path = c.work / "bom.json"
    path.write_bytes(b"\xef\xbb\xbf" + raw)
    c.run(["validate", str(path)], "validate with a byte-order mark")
    for name, data in cases.items():
        path = c.work / f"broken-{name}.json"
        path.write_bytes(data)
        for command in (["validate", str(path)], ["validate", str(path), "--json"], ["bounds", str(path)]):
            c.run(command, f"{command[0]} {name}", expect_refusal=True)
        path.unlink()


def special_inputs(c):
    fifo = c.work / "input.fifo"
    os.mkfifo(fifo)
    link_loop = c.work / "loop.json"
    os.symlink(link_loop, link_loop)
    for target in ["/dev/zero", "/dev/urandom", "/dev/null", str(fifo), str(c.work), "/nonexistent/cell.json",
                   str(link_loop), "/proc/self/mem", "/etc/shadow"]:
        for command in ("validate", "info", "report", "export"):
            args = [command, target] + (["--out", str(c.work / "unused")] if command == "export" else [])
            c.run(args, f"{command} {target}", expect_refusal=True, timeout=20)
    fifo.unlink()
    link_loop.unlink()


def hostile_outputs(c, cell_path):
    """Output targets that must be refused, or written without touching anything else."""
    base = c.work / "outputs"
    base.mkdir()
    fifo = base / "out.fifo"
    os.mkfifo(fifo)
    readonly = base / "readonly.json"
    readonly.write_text("keep me\n")
    readonly.chmod(0o444)
    dangling = base / "dangling.json"
    os.symlink(base / "nowhere" / "x.json", dangling)
    loop = base / "loop.json"
    os.symlink(loop, loop)
    rofolder = base / "rofolder"
    rofolder.mkdir()
    (rofolder / "note.txt").write_text("keep\n")
    rofolder.chmod(0o555)
    for target in [str(fifo), "/dev/full", "/dev/null", str(readonly), str(dangling), str(loop), str(base),
                   str(rofolder / "x.json"), "/proc/self/status", ""]:
        before = digest(base)
        c.run(["example", "paper-2014", "-o", target], f"example -o {target}", expect_refusal=True, timeout=20)
        if digest(base) != before:
            c.data_loss(f"example -o {target}", "a file beside the target changed")
    # Package and report folders that hold other files, or are the input itself.
    project = base / "project"
    project.mkdir()
    (project / "README.md").write_text("mine\n")
    (project / "cell.json").write_bytes(Path(cell_path).read_bytes())
    (project / "src").mkdir()
    (project / "src" / "main.c").write_text("int main(){}\n")
    for command in ("export", "report"):
        for out in [project, project / "cell.json", Path("/"), project / "src"]:
            before = digest(project)
            c.run([command, str(project / "cell.json"), "--out", str(out)], f"{command} --out {out}",
                  expect_refusal=True)
            if digest(project) != before:
                c.data_loss(f"{command} --out {out}", "a file the program did not write changed")
    fifo.unlink()
    rofolder.chmod(0o755)


def kills_and_full_disks(c, cell_path, rng, quick):
    """A package replaced while the program is killed or the disk fills: the old package or the
    new one, whole, never a mix, and nothing else in the folder touched."""
    out = c.work / "package"
    ok = c.run(["export", str(cell_path), "--out", str(out)], "export first package")
    if ok != "accepted":
        return
    reference = digest(out)
    (c.work / "beside.txt").write_text("beside\n")
    for i in range(5 if quick else 30):
        delay = rng.uniform(0.05, 3.0)
        c.inputs += 1
        p = subprocess.Popen([c.binary, "export", str(cell_path), "--out", str(out), "--mode", "rmin"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        p.kill()
        p.wait()
        now = digest(out)
        config = json.loads((out / "config.json").read_text()) if (out / "config.json").exists() else {}
        if now != reference and config.get("mode") != "rmin":
            c.data_loss(f"kill -9 after {delay:.2f} s", "package neither the old nor the new one")
        elif config.get("mode") == "rmin":
            c.counts["accepted"] += 1
            c.run(["export", str(cell_path), "--out", str(out)], "export back to the reference")
            reference = digest(out)
        else:
            c.counts["refused"] += 1  # killed before the replace: the old package, whole
        if (c.work / "beside.txt").read_text() != "beside\n":
            c.data_loss("kill -9", "a file beside the package changed")
    for fsize in [0, 1, 4096, 65536, 1 << 20]:
        before = digest(out)
        c.run(["export", str(cell_path), "--out", str(out), "--mode", "rmin"], f"export with a {fsize}-byte disk",
              fsize=fsize, expect_refusal=True)
        if digest(out) != before:
            c.data_loss(f"export with a {fsize}-byte disk", "the old package changed")
        report = c.work / "report"
        c.run(["report", str(cell_path), "--out", str(report)], f"report with a {fsize}-byte disk", fsize=fsize,
              expect_refusal=True)


def hostile_arguments(c, cell_path, rng, quick):
    numbers = ["nan", "inf", "-inf", "1e308", "-1e308", "1e-320", "", ",", "1,,2", "0x10", "1e", "--", "٣",
               "1,2,3,4,5", "1,2,3", "-0", " 1", "1 "]
    options = {
        "tensions": ["--r", "--pose", "--acc", "--alpha", "--omega", "--wrench", "--cable-model"],
        "feasibility": ["--r", "--cable-model"],
        "report": ["--trajectory", "--step", "--mode"],
        "export": ["--trajectory", "--mode", "--step"],
    }
    for command, opts in options.items():
        for opt in opts:
            for value in (rng.sample(numbers, 5) if quick else numbers):
                args = [command, str(cell_path), opt, value]
                if command in ("report", "export"):
                    args += ["--out", str(c.work / f"{command}-args")]
                c.run(args, f"{command} {opt} {value!r}", expect_refusal=True)
    for junk in ["-", "---x", "--help=3", "--json=1", "\x1b[2J", "a" * 10000]:
        for command in ("validate", "info", "bounds", "tensions", "example"):
            c.run([command, junk], f"{command} {junk[:20]!r}", expect_refusal=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("binary")
    parser.add_argument("--quick", action="store_true", help="a sample of each kind, in about a minute")
    parser.add_argument("--seed", type=int, default=2014)
    options = parser.parse_args()
    rng = random.Random(options.seed)
    with tempfile.TemporaryDirectory(prefix="cablecell-attack-") as work:
        c = Campaign(options.binary, work)
        cell_text = subprocess.run([c.binary, "example", "paper-2014"], capture_output=True, check=True).stdout.decode()
        cell_path = Path(work) / "paper.json"
        cell_path.write_text(cell_text)
        cell = json.loads(cell_text)
        for stage in (lambda: field_mutations(c, cell, options.quick, rng), lambda: broken_files(c, cell_text),
                      lambda: special_inputs(c), lambda: hostile_outputs(c, cell_path),
                      lambda: kills_and_full_disks(c, cell_path, rng, options.quick),
                      lambda: hostile_arguments(c, cell_path, rng, options.quick)):
            stage()
        for finding in c.findings:
            print(finding)
        print(f"inputs {c.inputs}: refused cleanly {c.counts['refused']}, accepted {c.counts['accepted']}, "
              f"crashes {c.counts['crash']}, hangs {c.counts['hang']}, unclear {c.counts['unclear']}, "
              f"data loss {c.counts['data loss']}")
        bad = c.counts["crash"] + c.counts["hang"] + c.counts["unclear"] + c.counts["data loss"]
        return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
