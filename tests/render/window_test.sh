#!/usr/bin/env bash
# The window backend through GLFW under Xvfb: three frames of the red triangle, whose last one
# must match the headless golden within the golden tolerance.
# usage: window_test.sh BUILD_DIR GOLDEN_DIR OUT_DIR
set -euo pipefail
build=$1 golden=$2 out=$3
mkdir -p "$out"
png="$out/window.tutorial02_red_triangle.png"
rm -f "$png"
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
command -v xvfb-run >/dev/null || { echo "FAIL: xvfb-run is missing (scripts/install-deps.sh installs it)"; exit 1; }
log="$out/window.log"
rc=0
timeout 120 xvfb-run -a -s "-screen 0 1024x768x24" \
  "$build/tutorial02_red_triangle/tutorial02_red_triangle" --backend window --frames 3 --size 512x384 --msaa 0 \
  --verbose --screenshot "$png" >"$log" 2>&1 || rc=$?
cat "$log"
[ "$rc" -eq 0 ] || { echo "FAIL: exit status $rc"; exit 1; }
grep -q '^backend: window' "$log" || { echo "FAIL: not the window backend"; exit 1; }
! grep -q 'GL error in' "$log" || { echo "FAIL: GL errors"; exit 1; }
"$build/tools/imgdiff" "$golden/tutorial02_red_triangle.png" "$png" --diff "$out/window.diff.png"
