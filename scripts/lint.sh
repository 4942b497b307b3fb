#!/usr/bin/env bash
# The tree's formatting (clang-format) and bug-finding checks (clang-tidy,
# .clang-tidy), on the release build's compile commands.
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
clang-format --dry-run --Werror "${files[@]}"
[[ -f build/release/compile_commands.json ]] || cmake --preset release >/dev/null
mapfile -t sources < <(git ls-files 'src/*.cpp' 'apps/*.cpp')
# clang-tidy counts the warnings it suppressed in system headers on stderr: drop that line.
printf '%s\n' "${sources[@]}" | xargs -P "$(nproc)" -n 4 \
  clang-tidy -p build/release --quiet --extra-arg=-Wno-unknown-warning-option 2>&1 |
  { grep -v 'warnings generated\.$' || true; }
echo "lint: clean"
