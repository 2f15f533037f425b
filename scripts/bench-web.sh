#!/usr/bin/env bash
# Frame times of lessons 16 and 18 in headless Chromium (SwiftShader, WebGL 2) beside the same
# lessons on llvmpipe (headless EGL), interleaved, at 1024x768 without MSAA (--benchmark: 330
# frames, the first 30 not timed). Needs the native build and the pages: scripts/web.sh.
#   scripts/bench-web.sh [--runs N]
set -euo pipefail
cd "$(dirname "$0")/.."
[ -f out/web/tutorial16_shadowmaps.html ] || scripts/web.sh
echo "bench-web: lesson 16 (full variant, the goldens' camera)"
/usr/bin/python3 bench/web_frame_times.py "$@" tutorial16_shadowmaps --camera 11,7,3,-110,-32
echo "bench-web: lesson 18 (the fountain)"
/usr/bin/python3 bench/web_frame_times.py "$@" tutorial18_particles
