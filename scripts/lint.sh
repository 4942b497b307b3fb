#!/usr/bin/env bash
# The tree's formatting (clang-format) and bug-finding checks (clang-tidy, .clang-tidy, on the
# release build's compile commands; a check that passed before on the same preprocessed file is
# not repeated). `scripts/lint.sh format` or `scripts/lint.sh tidy` runs one
# of the two; no argument runs both.
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
if [[ $what == all || $what == format ]]; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
  clang-format --dry-run --Werror "${files[@]}"
  echo "lint: formatting clean"
fi
if [[ $what == all || $what == tidy ]]; then
  [[ -f build/release/compile_commands.json ]] || cmake --preset release >/dev/null
  mapfile -t sources < <(git ls-files 'src/*.cpp' 'apps/*.cpp' 'python/*.cpp')
  # A file whose check would repeat one that passed on this machine is skipped (see the script).
  python3 scripts/clang_tidy_cached.py build/release "${sources[@]}"
  echo "lint: clang-tidy clean"
fi
