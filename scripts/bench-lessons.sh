#!/usr/bin/env bash
# Every lesson and variant with --benchmark at 1024x768 in one go (tools/bench_lessons.py): a table
# of ms per frame and per pass, and lesson 16's full/simple ratio, in out/bench/lessons.md. It
# asserts nothing and CI does not run it. To compare with an older commit, build it beside this
# one and pass its build folder:
#   git worktree add /tmp/old <commit> && cmake -S /tmp/old -B /tmp/old/build && cmake --build /tmp/old/build
#   scripts/bench-lessons.sh --baseline /tmp/old/build --runs 3
# --window: each in a window under Xvfb (--ui off --vsync off --msaa 0), interleaved with
# bench/bare_loops, the text's loops of lessons 1-4 and 18's billboards without ogl::App, and each
# one's ratio to its loop:
#   scripts/bench-lessons.sh --window --runs 3
# Other flags: --size WxH, --only NAME,..., --original-filter (ours with the original's texture
# filter), --software (llvmpipe), --help.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x build/tutorial01_window/tutorial01_window ] || [ ! -x build/bench/bare_loops ]; then
  echo "bench-lessons: building the default preset first"
  cmake --preset default >/dev/null
  cmake --build --preset default -j"$(nproc)" >/dev/null
fi
for arg in "$@"; do
  if [ "$arg" = --window ]; then
    echo "bench-lessons: in windows on a private Xvfb display"
    exec xvfb-run -a -s "-screen 0 2560x1600x24" python3 tools/bench_lessons.py "$@"
  fi
done
exec python3 tools/bench_lessons.py "$@"
