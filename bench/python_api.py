#!/usr/bin/env python3
"""The Python API against the program on the same job: the built-in house planned and its plan
document made, in process. The program's in-process time is its own "Command time" (from the
first option read to the plan file written, in a new process each time); the module's is the time
of fabplan.plan() seen from Python (the plan, the document checked, and the document as dicts), in
one process, so after its first call the tables are read and the heap is warm. Runs alternate, so
both see the machine alike; medians are reported, and their ratio (docs/performance.md).

    PYTHONPATH=build/release/python python3 bench/python_api.py --program build/release/fabplan
"""

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

import fabplan


def program_ms(program, plan_file):
    run = subprocess.run([program, "plan", "@house.ldr", "--json", plan_file, "--quiet"], capture_output=True,
                         text=True, check=True)
    return float(re.search(r"Command time: ([0-9.]+) ms", run.stdout).group(1))


def module_ms():
    start = time.perf_counter()
    result = fabplan.plan("@house.ldr")
    elapsed = (time.perf_counter() - start) * 1000
    assert result["buildable"]
    return elapsed


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--program", default="build/release/fabplan")
    parser.add_argument("--runs", type=int, default=30)
    args = parser.parse_args(argv)
    first_ms = module_ms()  # the first call pays for reading the built-in tables once
    cli, python = [], []
    with tempfile.TemporaryDirectory() as folder:
        plan_file = os.path.join(folder, "house.json")
        for _ in range(args.runs):
            cli.append(program_ms(args.program, plan_file))
            python.append(module_ms())
    cli_ms, python_ms = statistics.median(cli), statistics.median(python)
    print(f"house, config fast, {args.runs} runs each, alternating (fabplan {fabplan.__version__})")
    print(f"  program, in process (Command time): median {cli_ms:.3f} ms")
    print(f"  Python fabplan.plan():              median {python_ms:.3f} ms (first call {first_ms:.3f} ms)")
    print(f"  ratio Python / program:             {python_ms / cli_ms:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
