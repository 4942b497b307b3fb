#!/usr/bin/env python3
"""Runs clang-tidy on source files with a build's compile commands, in parallel, and skips a file
whose check would repeat one that passed on this machine: same preprocessed text (so the same
headers too), same flags, same .clang-tidy, same clang-tidy. Passes are remembered as empty files
in ~/.cache/fabplan/clang-tidy (FABPLAN_TIDY_CACHE to move it); findings never are.

    scripts/clang_tidy_cached.py BUILD_DIR FILE...

Prints clang-tidy's findings and exits 1 when any file has some.
"""
import concurrent.futures
import hashlib
import json
import os
import shlex
import subprocess
import sys
from pathlib import Path


def compile_flags(entry):
    args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
    flags, skip = [], False
    for a in args[1:]:
        if skip:
            skip = False
        elif a in ("-o", "-c"):
            skip = True
        else:
            flags.append(a)
    return args[0], flags


def check_key(entry, source_dir, salt):
    compiler, flags = compile_flags(entry)
    pre = subprocess.run([compiler, *flags, "-E", "-P", entry["file"]], cwd=entry["directory"],
                         capture_output=True)
    if pre.returncode != 0:
        return None  # let clang-tidy say what is wrong
    h = hashlib.sha256(salt)
    h.update(" ".join(flags).replace(source_dir, "<src>").encode())
    h.update(os.path.relpath(entry["file"], source_dir).encode())
    h.update(pre.stdout)
    return h.hexdigest()


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    build, files = Path(argv[1]).resolve(), [str(Path(f).resolve()) for f in argv[2:]]
    source_dir = str(Path(__file__).resolve().parent.parent)
    entries = {e["file"]: e for e in json.loads((build / "compile_commands.json").read_text())}
    cache = Path(os.environ.get("FABPLAN_TIDY_CACHE", Path.home() / ".cache/fabplan/clang-tidy"))
    cache.mkdir(parents=True, exist_ok=True)
    version = subprocess.run(["clang-tidy", "--version"], capture_output=True).stdout
    salt = version + (Path(source_dir) / ".clang-tidy").read_bytes()

    def run(path):
        entry = entries.get(path)
        key = check_key(entry, source_dir, salt) if entry else None
        if key and (cache / key).exists():
            return path, 0, "", True
        r = subprocess.run(["clang-tidy", "-p", str(build), "--quiet", "--extra-arg=-Wno-unknown-warning-option",
                            path], capture_output=True, text=True)
        # clang-tidy counts the warnings it suppressed in system headers on stderr: drop that line.
        out = "\n".join(l for l in (r.stdout + r.stderr).splitlines() if not l.endswith("warnings generated."))
        if r.returncode == 0 and key:
            (cache / key).touch()
        return path, r.returncode, out, False

    failed = cached = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as pool:
        for path, rc, out, hit in pool.map(run, files):
            cached += hit
            if out.strip():
                print(out)
            if rc != 0:
                failed += 1
                print(f"clang-tidy: findings in {os.path.relpath(path, source_dir)}", file=sys.stderr)
    print(f"clang-tidy: {len(files)} file(s), {cached} unchanged since a clean check, {failed} with findings")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
