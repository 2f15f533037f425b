#!/usr/bin/env bash
# Re-renders tests/golden/*.png from tests/render/cases.txt: our own lessons on llvmpipe
# (EGL) at 512x384. Look at every image before committing it.
# usage: scripts/render-goldens.sh [NAME...]   (default: every case)
#        BUILD_DIR=build-x scripts/render-goldens.sh ...   (an already built other build folder)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${BUILD_DIR:-build}
if [ -z "${BUILD_DIR:-}" ]; then
  cmake --preset default >/dev/null
  cmake --build --preset default -j"$(nproc)" >/dev/null
fi
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
mkdir -p tests/golden
while read -r name lesson flags; do
  case "$name" in ''|'#'*) continue ;; esac
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  echo "render-goldens: $name"
  eval "args=($flags)"  # words, with quotes as CMake's separate_arguments reads them ("Hello, world!")
  "$build/$lesson/$lesson" --backend egl --software --size 512x384 --screenshot "tests/golden/$name.png" "${args[@]}" >/dev/null
done < tests/render/cases.txt

# The overlay's goldens (tests/render/overlay_test.cpp compares them with a looser rule: their
# frame times are measured, so they differ from run to run).
while read -r name lesson flags; do
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  echo "render-goldens: $name"
  eval "args=($flags)"
  "$build/$lesson/$lesson" --backend egl --software --size 512x384 --screenshot "tests/golden/$name.png" "${args[@]}" >/dev/null
done <<'CASES'
tutorial16_shadowmaps-ui tutorial16_shadowmaps --ui on --camera 11,7,3,-110,-32 --frames 5
tutorial17_rotations-ui tutorial17_rotations --ui on --frames 30
CASES
