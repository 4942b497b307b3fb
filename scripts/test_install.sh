#!/usr/bin/env bash
# The installed package on its own: installs the release build into a fresh prefix, then, from a
# folder outside the source tree and with nothing of it on any path, builds and runs
# examples/plugin against find_package(fabplan) and runs the Python example with the installed
# module. Run after scripts/test.sh (it installs what that built). Usage: scripts/test_install.sh [PREFIX]
set -euo pipefail
cd "$(dirname "$0")/.."
build=build/release
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=${1:-$work/prefix}
cmake --install "$build" --prefix "$prefix" >/dev/null
echo "test_install: installed into $prefix"

# Only the install: the example is copied out of the prefix, as a user would take it.
cp -r "$prefix/share/fabplan/examples/plugin" "$work/plugin"
cmake -S "$work/plugin" -B "$work/plugin-build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  >/dev/null
cmake --build "$work/plugin-build" -j "$(nproc 2>/dev/null || echo 2)" >/dev/null
plugin=$(find "$work/plugin-build" -maxdepth 1 -type f -perm -u+x | head -n 1)
[[ -n $plugin ]] || { echo "test_install: the plugin example built no program" >&2; exit 1; }
"$plugin" > "$work/plugin.out"
grep -q "^Status: solved" "$work/plugin.out" || { cat "$work/plugin.out"; echo "test_install: plugin did not solve" >&2; exit 1; }
echo "test_install: examples/plugin built against the package and planned ($(basename "$plugin"))"

# The Python example, the module found only in the prefix: every System example model is buildable
# with the top tool's cell.
# The interpreter the module was built for (CMake found it), else python3.
python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' "$build/CMakeCache.txt")
site=$(find "$prefix" -type d -name dist-packages | head -n 1)
(cd "$work" && env -u PYTHONPATH PYTHONPATH="$site" PYTHONNOUSERSITE=1 \
  "${python:-python3}" "$prefix/share/fabplan/examples/python/buildable.py" "$prefix/share/fabplan/examples/system" \
  --cell "$prefix/share/fabplan/examples/cells/system-one-robot.json" --csv "$work/buildable.csv")
head -n 1 "$work/buildable.csv" | grep -qx "structure,buildable,steps,reason"
rows=$(($(wc -l < "$work/buildable.csv") - 1))
buildable=$(grep -c '^[^,]*,True,' "$work/buildable.csv" || true)
[[ $rows -ge 3 && $buildable -eq $rows ]] || {
  cat "$work/buildable.csv"
  echo "test_install: expected every model buildable, one row each" >&2
  exit 1
}
echo "test_install: examples/python/buildable.py wrote $rows row(s) with the installed module"
"$prefix/bin/fabplan" --version
