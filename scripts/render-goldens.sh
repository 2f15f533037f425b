#!/usr/bin/env bash
# Re-renders tests/golden/*.png from tests/render/cases.txt: our own lessons on llvmpipe
# (EGL) at 512x384. Look at every image before committing it.
# usage: scripts/render-goldens.sh [NAME...]   (default: every case)
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset default >/dev/null
cmake --build --preset default -j"$(nproc)" >/dev/null
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
mkdir -p tests/golden
while read -r name lesson flags; do
  case "$name" in ''|'#'*) continue ;; esac
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  echo "render-goldens: $name"
  # shellcheck disable=SC2086  # flags are words
  build/"$lesson"/"$lesson" --backend egl --software --size 512x384 --screenshot "tests/golden/$name.png" $flags >/dev/null
done < tests/render/cases.txt
