#!/usr/bin/env bash
# Second command of the README: builds and runs every test.
#  1. the default build: unit, render (egl + osmesa goldens), first-principles, stability, window;
#  2. the asan preset (clang, AddressSanitizer + UndefinedBehaviorSanitizer + LeakSanitizer): the
#     same suite again but for the render cases in a window (label window-case) and the osmesa
#     runs of each lesson's later cases (label osmesa-variant) and of the headless checks, plus the
#     libFuzzer targets for a fixed number of inputs each.
#  3. the web preset (scripts/web.sh): every lesson's page in headless Chromium (label web), but
#     the slowest cases (label web-slow: lesson 18's long fountains).
# Extra arguments go to every ctest run (e.g. -R tutorial16).
set -euo pipefail
cd "$(dirname "$0")/.."
for preset in default asan; do
  echo "test: configuring and building the $preset preset (build dir: $( [ $preset = default ] && echo build || echo build-asan ))"
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j"$(nproc)"
  echo "test: running ctest --preset $preset"
  if [ "$preset" = default ]; then
    ctest --preset "$preset" "$@"
    scripts/web.sh
    echo "test: running ctest --preset web (but the slowest cases, label web-slow)"
    ctest --preset web -LE web-slow --no-tests=ignore "$@"  # -L unit, say, selects no web test
  else
    # The render cases in a window add nothing under the sanitizers that their headless runs
    # and window_checks (which drive the window code) do not: they run in the default build only.
    # So do the osmesa runs of a lesson's later cases and the osmesa instances of the headless
    # first-principles checks: the lesson code is the egl run's, and each lesson's first case
    # still drives the osmesa context (tests/render/CMakeLists.txt).
    ctest --preset "$preset" --label-exclude 'window-case|osmesa-variant' -E '^Headless/.*/"osmesa"$' "$@"
  fi
done
