#!/usr/bin/env bash
# Second command of the README: builds and runs every test (unit, render on egl and osmesa,
# first-principles checks, the window test under Xvfb).
set -euo pipefail
cd "$(dirname "$0")/.."
echo "test: configuring and building (build/)"
cmake --preset default >/dev/null
cmake --build --preset default -j"$(nproc)"
echo "test: running ctest"
ctest --preset default "$@"
