#!/usr/bin/env bash
# First command of the README: installs what is missing, builds, and runs a lesson — in a
# window when there is a display, otherwise headless, saving a screenshot.
# usage: scripts/setup.sh [LESSON]   (default tutorial04_colored_cube)
set -euo pipefail
cd "$(dirname "$0")/.."
lesson=${1:-tutorial04_colored_cube}
scripts/install-deps.sh
echo "setup: configuring and building (build/)"
cmake --preset default >/dev/null
cmake --build --preset default -j"$(nproc)"
shot="$PWD/build/$lesson/$lesson.png"
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  echo "setup: running $lesson in a window (ESC quits; the last frame goes to $shot)"
else
  echo "setup: no display, running $lesson headless"
fi
build/"$lesson"/"$lesson" --screenshot "$shot"
