#!/usr/bin/env bash
# Builds every lesson and the playground for the browser (WebGL 2, emscripten) into out/web/:
# a page per lesson and index.html, the gallery. The pages take their assets from the native
# build, which this builds first when it has none.
#   scripts/web.sh            then: python3 -m http.server -d out/web 8000, and open
#                             http://127.0.0.1:8000/
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x build/tools/imgdiff ] || [ ! -f build/assets/suzanne.obj ] || [ ! -f build/assets/lightmap.DDS ]; then
  echo "web: building the native build's assets and imgdiff first (build/)"
  cmake --preset default >/dev/null
  cmake --build --preset default -j"$(nproc)" --target ogl_assets imgdiff
fi
echo "web: configuring and building the web preset (build dir: build-web, pages: out/web)"
cmake --preset web >/dev/null
cmake --build --preset web -j"$(nproc)"
echo "web: open the pages with: python3 -m http.server -d out/web 8000, then http://127.0.0.1:8000/"
