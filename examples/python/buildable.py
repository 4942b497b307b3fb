#!/usr/bin/env python3
"""Which structures of a folder can a robot build, and in how many steps?

Plans every model file of FOLDER (LDraw .ldr/.mpd, BrickGPT .txt, APEX-MR .json) with its parts
coming from feeders onto an empty plate, on all cores (fabplan lets the GIL go while it plans),
and writes one CSV row per structure: structure, buildable, steps, reason.

    python3 examples/python/buildable.py examples/system --cell examples/cells/system-one-robot.json
"""

import argparse
import concurrent.futures
import csv
import os
import pathlib
import sys

import fabplan

MODEL_SUFFIXES = {".ldr", ".mpd", ".txt", ".json"}


def check(path, cell, time_limit):
    """One CSV row for one structure."""
    try:
        result = fabplan.plan(path, feeders="auto", cell=cell, time_limit=time_limit)
    except fabplan.InputError as e:
        return {"structure": path.name, "buildable": False, "steps": 0, "reason": f"bad input: {e}"}
    return {"structure": path.name, "buildable": result["buildable"], "steps": result["steps"],
            "reason": result["reason"]}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=pathlib.Path)
    parser.add_argument("--csv", type=pathlib.Path, default=None, help="output file (default: standard output)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="structures planned at once")
    parser.add_argument("--cell", type=pathlib.Path, default=None,
                        help="cell file (default: the built-in cell, one robot with side jaws)")
    parser.add_argument("--time-limit", type=float, default=60.0, help="seconds of search per structure")
    args = parser.parse_args(argv)
    if not args.folder.is_dir():
        parser.error(f"{args.folder}: not a folder")
    models = sorted(p for p in args.folder.iterdir() if p.suffix.lower() in MODEL_SUFFIXES and p.is_file())
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        rows = list(pool.map(lambda p: check(p, args.cell, args.time_limit), models))
    out = open(args.csv, "w", newline="", encoding="utf-8") if args.csv else sys.stdout
    try:
        writer = csv.DictWriter(out, fieldnames=["structure", "buildable", "steps", "reason"], lineterminator="\n")
        writer.writeheader()
        writer.writerows(rows)
    finally:
        if args.csv:
            out.close()
    buildable = sum(r["buildable"] for r in rows)
    print(f"{buildable} of {len(rows)} structure(s) buildable", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
