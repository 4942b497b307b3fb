#!/usr/bin/env bash
# Builds and runs every test. `scripts/test.sh` uses the release preset, and then tests the
# installed package on its own (scripts/test_install.sh); `scripts/test.sh asan` the
# AddressSanitizer + UBSan build of the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
jobs=$(nproc 2>/dev/null || echo 2)
cmake --preset "$preset"
cmake --build --preset "$preset" -j "$jobs"
ctest --preset "$preset" -j "$jobs"
if [[ $preset == release ]]; then scripts/test_install.sh; fi
