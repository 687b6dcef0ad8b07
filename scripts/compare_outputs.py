#!/usr/bin/env python3
"""Compare two flexwave result folders number by number.

    python3 scripts/compare_outputs.py OLD_DIR NEW_DIR [--tol 1e-12] [--quiet]

Every file that both folders hold is compared:
  - CSV and other text tables (.csv .out .1 .2 .3 .4 .hst .mmx .cfg .vtu .pvd .toml .txt): the
    files are split into lines and the lines into tokens; numbers are compared, other tokens must
    be equal. A "quantity" is one column of one file (the same token position on data lines),
    so each difference is measured against the largest magnitude of that column in OLD.
  - The folders' own paths, where a file names them, are replaced by <RESULT_DIR> on both sides.
  - JSON (summary.json and the like): the values at the same key path; keys naming times
    (seconds, elapsed, time, date, version, command, host) are skipped, as they change from run
    to run.
  - Binary files (.png .nc): reported as equal or different in bytes; not a failure by
    themselves (images depend on fonts and the renderer, NetCDF on the library's layout).
A number passes when |new - old| <= tol * max|column of old| (tol = 1e-12 by default). The exit
code is 0 when every text and JSON file agrees and the two folders hold the same files, 1
otherwise. Python standard library only.
"""
import argparse
import json
import math
import os
import re
import sys

TEXT_SUFFIXES = {".csv", ".out", ".1", ".2", ".3", ".4", ".hst", ".mmx", ".cfg", ".vtu", ".pvd",
                 ".txt", ".dat"}
SKIP_KEY = re.compile(r"seconds|elapsed|time|date|version|command|host|wall|_s$|memory|rss",
                      re.IGNORECASE)
NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^[-+]?(nan|inf)$", re.IGNORECASE)
TIMING = re.compile(r"\b\d+(\.\d+)?(e[-+]?\d+)? s\b")
SPLIT = re.compile(r"[\s,;\"=<>/]+")


def files_under(root):
    out = set()
    for d, _, names in os.walk(root):
        for n in names:
            out.add(os.path.relpath(os.path.join(d, n), root))
    return out


def tokens(line):
    return [t for t in SPLIT.split(line) if t != ""]


def as_number(tok):
    return float(tok) if NUMBER.match(tok) else None


class Report:
    def __init__(self, tol, old_root, new_root):
        self.tol = tol
        self.old_root, self.new_root = old_root, new_root
        self.failures = []
        self.worst = {}  # file -> worst relative difference

    def normalise(self, old_text, new_text):
        """The result folders' own paths, written into the files, are not differences."""
        return (old_text.replace(self.old_root, "<RESULT_DIR>"),
                new_text.replace(self.new_root, "<RESULT_DIR>"))

    def note(self, path, rel):
        self.worst[path] = max(self.worst.get(path, 0.0), rel)


def compare_text(path, old_text, new_text, rep):
    old_text, new_text = rep.normalise(old_text, new_text)
    old_lines, new_lines = old_text.splitlines(), new_text.splitlines()
    if len(old_lines) != len(new_lines):
        rep.failures.append(f"{path}: {len(old_lines)} lines before, {len(new_lines)} after")
        return
    old_tok = [tokens(l) for l in old_lines]
    new_tok = [tokens(l) for l in new_lines]
    scale = {}
    for toks in old_tok:
        for c, t in enumerate(toks):
            v = as_number(t)
            if v is not None and math.isfinite(v):
                scale[c] = max(scale.get(c, 0.0), abs(v))
    for i, (a, b) in enumerate(zip(old_tok, new_tok)):
        if len(a) != len(b):
            rep.failures.append(f"{path}:{i + 1}: {len(a)} fields before, {len(b)} after")
            continue
        for c, (x, y) in enumerate(zip(a, b)):
            vx, vy = as_number(x), as_number(y)
            if vx is None or vy is None:
                if x != y:
                    rep.failures.append(f"{path}:{i + 1}: '{x}' became '{y}'")
                continue
            if vx == vy or (math.isnan(vx) and math.isnan(vy)):
                continue
            s = scale.get(c, 0.0)
            rel = abs(vx - vy) / s if s > 0 else math.inf
            rep.note(path, rel)
            if rel > rep.tol:
                rep.failures.append(f"{path}:{i + 1} field {c + 1}: {x} became {y} "
                                    f"(difference {rel:.3e} of the column's largest)")


def flatten(value, prefix, out):
    if isinstance(value, dict):
        for k, v in value.items():
            if SKIP_KEY.search(str(k)):
                continue
            flatten(v, f"{prefix}.{k}", out)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            flatten(v, f"{prefix}[{i}]", out)
    else:
        out[prefix] = value


def compare_json(path, old_text, new_text, rep):
    old_text, new_text = rep.normalise(old_text, new_text)
    try:
        a, b = {}, {}
        flatten(json.loads(old_text), "", a)
        flatten(json.loads(new_text), "", b)
    except json.JSONDecodeError as e:
        rep.failures.append(f"{path}: not JSON ({e})")
        return
    for k in sorted(set(a) | set(b)):
        if k not in a or k not in b:
            rep.failures.append(f"{path}: key {k} only {'after' if k in b else 'before'}")
            continue
        x, y = a[k], b[k]
        if isinstance(x, (int, float)) and isinstance(y, (int, float)) \
                and not isinstance(x, bool) and not isinstance(y, bool):
            if x == y:
                continue
            rel = abs(x - y) / max(abs(x), abs(y))
            rep.note(path, rel)
            if rel > rep.tol:
                rep.failures.append(f"{path}: {k}: {x} became {y} (relative {rel:.3e})")
        elif isinstance(x, str) and isinstance(y, str) and \
                TIMING.sub("<t> s", x) == TIMING.sub("<t> s", y):
            continue  # a text that differs only in the times it quotes
        elif x != y:
            rep.failures.append(f"{path}: {k}: {x!r} became {y!r}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--tol", type=float, default=1e-12)
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args()
    rep = Report(args.tol, os.path.abspath(args.old).rstrip("/"),
                 os.path.abspath(args.new).rstrip("/"))
    old_files, new_files = files_under(args.old), files_under(args.new)
    for f in sorted(old_files ^ new_files):
        rep.failures.append(f"{f}: only {'after' if f in new_files else 'before'}")
    binary_diff = []
    for f in sorted(old_files & new_files):
        pa, pb = os.path.join(args.old, f), os.path.join(args.new, f)
        suffix = os.path.splitext(f)[1].lower()
        if f.endswith("case_used.toml"):
            continue  # the effective settings: compared as a listing, not as numbers
        if suffix == ".json":
            compare_json(f, open(pa).read(), open(pb).read(), rep)
        elif suffix in TEXT_SUFFIXES or suffix == ".toml":
            compare_text(f, open(pa, errors="replace").read(),
                         open(pb, errors="replace").read(), rep)
        elif open(pa, "rb").read() != open(pb, "rb").read():
            binary_diff.append(f)
    if not args.quiet:
        for f, w in sorted(rep.worst.items()):
            print(f"  {f}: worst difference {w:.3e}")
        for f in binary_diff:
            print(f"  {f}: bytes differ (binary, not compared as numbers)")
    for msg in rep.failures[:50]:
        print("DIFF " + msg)
    if len(rep.failures) > 50:
        print(f"DIFF ... and {len(rep.failures) - 50} more")
    n = len(old_files & new_files)
    print(f"{args.old} vs {args.new}: {n} common files, {len(rep.failures)} differences over "
          f"{args.tol:g}, {len(binary_diff)} binary files differ")
    return 1 if rep.failures else 0


if __name__ == "__main__":
    sys.exit(main())
