#!/usr/bin/env bash
# Installs what ogl-tutorials needs on Debian 12, skipping what is already there.
# scripts/install-deps.sh [--docs]
set -euo pipefail

packages=(
  cmake make g++ clang libclang-rt-14-dev pkg-config
  libglfw3-dev libx11-dev libglew-dev libglm-dev
  libegl-dev libgl1-mesa-dev libgl1-mesa-dri libegl-mesa0 libosmesa6-dev
  libstb-dev libtinyobjloader-dev libassimp-dev fonts-dejavu-core libimgui-dev
  libgtest-dev googletest libbenchmark-dev
  xvfb xauth xdotool
  python3-matplotlib
  libbullet-dev
  emscripten node-acorn chromium  # the web build and its tests in a real browser (scripts/web.sh)
)
# --docs: also what scripts/render-pages.sh needs to look at the pages (not needed by the tests).
if [ "${1:-}" = "--docs" ]; then packages+=(pandoc python3-pil fonts-wqy-microhei); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: everything is installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
