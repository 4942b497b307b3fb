#!/usr/bin/env python3
"""Mutation fuzzing of the fabplan program as a user would attack it: mutated LDraw models, plan
files and cell files through the commands that read them. A run is a finding when the program
exits 30 (internal error), dies of a signal (a crash, or a sanitizer's abort) or outlasts the
timeout; each finding is saved with the command that showed it.

    scripts/cli_fuzz.py build/asan/fabplan --runs 10000 --out build/cli-fuzz [--jobs N]

Exit 0 when there was no finding, 1 otherwise. Mutations are seeded (--seed), so a run repeats.
"""

import argparse
import concurrent.futures
import json
import os
import random
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXPECTED = {0, 1, 10, 11, 20}  # solved/valid, invalid plan, no plan, limit, bad input
HOSTILE_NUMBERS = ["1e999", "-1e999", "1e308", "-0", "0", "1e-320", "18446744073709551616", "-9223372036854775809",
                   "2147483648", "NaN", "inf", "0x7fffffff", "99999999999999999999999", "4.9e-324", "-1"]
HOSTILE_TEXT = ["\n", "\r", "\x00", "\x1b[31m", "<!--<script>", "</script>", "$OUT[1]=TRUE", "\nHALT\n", "a" * 300,
                "../../etc/passwd", "/dev/zero", "@house.ldr", "ä", "\u2028", "\\", "\""]
LDRAW_LINES = ["0 FILE sub.ldr", "0 NOFILE", "1 16 0 0 0 1 0 0 0 1 0 0 0 1 sub.ldr", "1 4 0 -24 0 1 0 0 0 1 0 0 0 1 3011.dat",
               "1 4 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat", "0 STEP", "2 24 0 0 0 1 1 1", "7 junk", "1", "1 x y z"]


def mutate_text(text: str, rng: random.Random) -> str:
    lines = text.split("\n")
    for _ in range(rng.randint(1, 4)):
        choice = rng.randrange(9)
        k = rng.randrange(len(lines)) if lines else 0
        if choice == 0 and lines:  # a field replaced by a hostile number
            fields = lines[k].split(" ")
            fields[rng.randrange(len(fields))] = rng.choice(HOSTILE_NUMBERS)
            lines[k] = " ".join(fields)
        elif choice == 1 and lines:
            lines.insert(k, rng.choice(LDRAW_LINES))
        elif choice == 2 and lines:
            del lines[k]
        elif choice == 3 and lines:  # a line repeated many times
            lines[k:k] = [lines[k]] * rng.choice([2, 10, 1000])
        elif choice == 4 and lines:
            pos = rng.randrange(len(lines[k]) + 1)
            lines[k] = lines[k][:pos] + rng.choice(HOSTILE_TEXT) + lines[k][pos:]
        elif choice == 5:  # truncated
            joined = "\n".join(lines)
            return joined[: rng.randrange(len(joined) + 1)]
        elif choice == 6 and lines:  # bytes flipped
            chars = list(lines[k])
            for _ in range(rng.randint(1, 3)):
                if chars:
                    chars[rng.randrange(len(chars))] = chr(rng.randrange(1, 256))
            lines[k] = "".join(chars)
        elif choice == 7 and len(lines) > 1:
            j = rng.randrange(len(lines))
            lines[k], lines[j] = lines[j], lines[k]
        elif choice == 8:
            lines.append(rng.choice(LDRAW_LINES))
    return "\n".join(lines)


def mutate_json(doc, rng: random.Random, depth: int = 0):
    """A structural mutation of a JSON document (values, types, keys, nesting)."""
    if isinstance(doc, dict) and doc and rng.random() < 0.7:
        key = rng.choice(list(doc))
        action = rng.randrange(5)
        if action == 0:
            doc[key] = mutate_json(doc[key], rng, depth + 1)
        elif action == 1:
            del doc[key]
        elif action == 2:
            doc[key] = rng.choice([None, True, [], {}, "", rng.choice(HOSTILE_TEXT), -1, 0, 10**30, 1.5])
        elif action == 3:
            doc[rng.choice(HOSTILE_TEXT)] = 1
        else:
            doc[key] = mutate_json(doc[key], rng, depth + 1)
        return doc
    if isinstance(doc, list) and doc and rng.random() < 0.7:
        k = rng.randrange(len(doc))
        action = rng.randrange(4)
        if action == 0:
            doc[k] = mutate_json(doc[k], rng, depth + 1)
        elif action == 1:
            del doc[k]
        elif action == 2:
            doc.insert(k, doc[k])
        else:
            doc.reverse()
        return doc
    if isinstance(doc, str):
        return rng.choice([doc + rng.choice(HOSTILE_TEXT), rng.choice(HOSTILE_TEXT), "", doc * 50, 7])
    if isinstance(doc, (int, float)) and not isinstance(doc, bool):
        return rng.choice([doc * 1000, -doc, 0, doc + 0.5, "x", None, 10**20, -(10**20)])
    return rng.choice([None, 0, "", [], {}])


def mutate_json_text(text: str, rng: random.Random) -> str:
    r = rng.random()
    if r < 0.6:
        return json.dumps(mutate_json(json.loads(text), rng), ensure_ascii=rng.random() < 0.5)
    if r < 0.7:  # a number the parser cannot hold, somewhere
        doc = text.split(",")
        k = rng.randrange(len(doc))
        return ",".join(doc[:k] + [doc[k].split(":")[0] + ": " + rng.choice(HOSTILE_NUMBERS)] + doc[k + 1 :])
    if r < 0.75:  # deep nesting
        n = rng.choice([100, 10000, 100000])
        return text.replace("{", "{\"deep\": " + "[" * n + "]" * n + ",", 1)
    return mutate_text(text, rng)


def seeds(fabplan: str, work: Path):
    """The files mutants grow from: the examples, and plans the program makes of them."""
    models = sorted((ROOT / "examples" / "duplo").glob("*.ldr")) + sorted((ROOT / "tests" / "data" / "ldraw").glob("*.*"))
    models = [m for m in models if m.stat().st_size < 20000]
    cells = sorted((ROOT / "examples" / "cells").glob("*.json"))
    plans = []
    for k, extra in enumerate([[], ["--scatter", "3"], ["--cell", str(cells[0]), "--feeders", "auto"] if cells else []]):
        out = work / f"seed-plan-{k}.json"
        subprocess.run([fabplan, "plan", "-q", "--json", str(out)] + extra, capture_output=True, timeout=120)
        if out.exists():
            plans.append(out)
    return models, plans, cells


def commands(kind: str, path: str, work: Path, rng: random.Random):
    limits = ["--time-limit", "20"]
    if kind == "ldraw":
        return rng.choice([["plan", "-q", path, "--scene", "@house-scene.ldr"], ["plan", "-q", "@house.ldr", "--scene", path],
                           ["plan", "-q", path, "--feeders", "auto"], ["plan", "-q", path, "--scatter", "2"]]) + limits
    if kind == "plan":
        out = str(work / "out")
        return rng.choice([["validate", "@house.ldr", "-", path], ["simulate", path, "--json", out + ".timeline.json"],
                           ["export", path, "--krl", out + "-krl", "--force"], ["view", path, "-o", out + ".html"],
                           ["instructions", path, "-o", out + "-instructions"]]) + limits
    return ["plan", "-q", "--cell", path] + limits


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("fabplan")
    parser.add_argument("--runs", type=int, default=1000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=60)
    parser.add_argument("--out", default="build/cli-fuzz")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    a = parser.parse_args()
    a.fabplan = str(Path(a.fabplan).resolve())  # the runs start in a scratch folder
    rng = random.Random(a.seed)
    out = Path(a.out)
    findings = out / "findings"
    findings.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix="fabplan-cli-fuzz-"))
    models, plans, cells = seeds(a.fabplan, work)
    pools = {"ldraw": models, "plan": plans, "cell": cells}
    env = dict(os.environ, ASAN_OPTIONS="detect_leaks=1:abort_on_error=1",
               UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1")
    # The mutants are made here, in order, from the one seeded generator; they run on --jobs
    # workers, each in a folder of its own.
    def mutant_of(run: int):
        kind = ["ldraw", "plan", "cell"][run % 3]
        text = rng.choice(pools[kind]).read_text(encoding="utf-8", errors="replace")
        mutant = mutate_text(text, rng) if kind == "ldraw" else mutate_json_text(text, rng)
        return run, kind, mutant, rng.random()

    def execute(job):
        run, kind, mutant, choice = job
        folder = work / f"run-{run % (4 * a.jobs)}"
        shutil.rmtree(folder, ignore_errors=True)
        folder.mkdir()
        path = folder / ("mutant.ldr" if kind == "ldraw" else "mutant.json")
        path.write_text(mutant, encoding="utf-8", errors="surrogateescape")
        argv = commands(kind, str(path), folder, random.Random(choice))
        try:
            p = subprocess.run([a.fabplan] + argv, capture_output=True, timeout=a.timeout, env=env, cwd=folder)
            code, err = p.returncode, p.stderr.decode(errors="replace")
        except subprocess.TimeoutExpired:
            code, err = "timeout", ""
        if code not in EXPECTED:
            target = findings / f"{run:05d}-{kind}-{code}"
            target.mkdir(exist_ok=True)
            shutil.copy(path, target / path.name)
            (target / "command.txt").write_text(" ".join(argv) + "\n" + err[-4000:])
            print(f"finding {run}: exit {code}: fabplan {' '.join(argv)}\n{err[-600:]}", flush=True)
        return code

    counts = {}
    found = 0
    done = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.jobs) as pool:
        for first in range(0, a.runs, 100):  # in batches, so the mutants are not all held at once
            batch = [mutant_of(run) for run in range(first, min(first + 100, a.runs))]
            for code in pool.map(execute, batch):
                done += 1
                counts[code] = counts.get(code, 0) + 1
                found += code not in EXPECTED
                if done % 500 == 0:
                    print(f"{done} runs, exits {dict(sorted(counts.items(), key=str))}", flush=True)
    shutil.rmtree(work, ignore_errors=True)
    print(f"cli_fuzz: {a.runs} runs, exits {dict(sorted(counts.items(), key=str))}, findings {found} (in {findings})")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
