#!/usr/bin/env bash
# Installs what fabplan needs to build and test on Debian 12, as root; installs
# nothing that is already there. Safe to run again. Also installs the viewer's
# npm packages and builds its page script (viewer/dist/viewer.js), which the
# fabplan build embeds: run this before cmake.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake ninja-build pkg-config python3 clang-format clang-tidy
          libeigen3-dev nlohmann-json3-dev libcli11-dev
          libgtest-dev libgmock-dev libbenchmark-dev
          liborocos-kdl-dev ccache
          pybind11-dev python3-dev  # the Python module (python/)
          clang libclang-rt-14-dev)  # clang and libFuzzer: scripts/fuzz.sh

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# The viewer: node and npm (any install of them will do), Chromium for its browser tests.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then missing+=(nodejs npm); fi
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: these Debian packages are missing and installing them needs root: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all build dependencies are installed"
fi

# Chromium is only needed by the viewer's browser test, which is skipped without it.
if ! command -v chromium >/dev/null; then
  if [[ $(id -u) -ne 0 ]]; then
    echo "setup: chromium is missing (the viewer's browser test will be skipped); installing it needs root" >&2
  else
    echo "setup: installing chromium"
    export DEBIAN_FRONTEND=noninteractive
    { apt-get update -qq && apt-get install -y -qq --no-install-recommends chromium; } ||
      echo "setup: chromium could not be installed: the viewer's browser test will be skipped" >&2
  fi
fi

# The viewer's packages (package-lock.json) and its bundle, when missing or out of date.
cd viewer
if [[ ! -f node_modules/.package-lock.json || package-lock.json -nt node_modules/.package-lock.json ]]; then
  echo "setup: installing the viewer's npm packages"
  npm ci --no-audit --no-fund --loglevel=error
fi
if [[ ! -f dist/viewer.js || -n $(find src package-lock.json -newer dist/viewer.js -print -quit) ]]; then
  echo "setup: building the viewer (viewer/dist/viewer.js)"
  npm run --silent build
else
  echo "setup: the viewer is built"
fi
