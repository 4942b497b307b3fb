#!/usr/bin/env python3
"""Compares two folders written by scripts/timeline_set.sh: every timeline must
have the same steps, samples and times (and cycle_time_s / sequential_time_s),
and every plan the same steps. Prints one line per file that differs, then a
summary; exits 1 when any differs.

    scripts/compare_timelines.py BEFORE_DIR AFTER_DIR [--tolerance 1e-9]
"""
import json
import sys
from pathlib import Path


def close(a, b, tol):
    if isinstance(a, float) or isinstance(b, float):
        return isinstance(a, (int, float)) and isinstance(b, (int, float)) and abs(a - b) <= tol
    if isinstance(a, list) and isinstance(b, list):
        return len(a) == len(b) and all(close(x, y, tol) for x, y in zip(a, b))
    if isinstance(a, dict) and isinstance(b, dict):
        return a.keys() == b.keys() and all(close(a[k], b[k], tol) for k in a)
    return a == b


def first_difference(a, b, tol, where=""):
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if k not in a or k not in b:
                return f"{where}.{k}: only in {'after' if k in b else 'before'}"
            d = first_difference(a[k], b[k], tol, f"{where}.{k}")
            if d:
                return d
        return None
    if isinstance(a, list) and isinstance(b, list):
        if len(a) != len(b):
            return f"{where}: {len(a)} items before, {len(b)} after"
        for i, (x, y) in enumerate(zip(a, b)):
            d = first_difference(x, y, tol, f"{where}[{i}]")
            if d:
                return d
        return None
    return None if close(a, b, tol) else f"{where}: {json.dumps(a)[:80]} before, {json.dumps(b)[:80]} after"


TIMELINE_FIELDS = ("cycle_time_s", "sequential_time_s", "steps", "samples", "issues")


def main(argv):
    tol = 1e-9
    if "--tolerance" in argv:
        i = argv.index("--tolerance")
        tol = float(argv[i + 1])
        del argv[i:i + 2]
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    before, after = Path(argv[1]), Path(argv[2])
    names = sorted(p.name for p in before.glob("*.json"))
    if not names:
        print(f"compare_timelines: no JSON files in {before}", file=sys.stderr)
        return 2
    differ = 0
    for name in names:
        other = after / name
        if not other.exists():
            print(f"{name}: missing in {after}")
            differ += 1
            continue
        a, b = json.loads((before / name).read_text()), json.loads(other.read_text())
        fields = TIMELINE_FIELDS if name.endswith(".timeline.json") else ("steps",)
        for field in fields:
            d = first_difference(a.get(field), b.get(field), tol, field)
            if d:
                print(f"{name}: {d}")
                differ += 1
                break
    print(f"compare_timelines: {len(names) - differ} of {len(names)} files the same")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
