#!/usr/bin/env bash
# One render case of tests/render/cases.txt in a real window: GLFW on its own Xvfb server (GLX on
# llvmpipe), without MSAA unless the case asks, at the golden's 512x384, with a fixed --dt so that time moves by frames
# exactly as headless. Exit 0, zero GL errors, and the last frame must match the headless golden
# within the golden tolerance.
# usage: window_case.sh BUILD_DIR GOLDEN_DIR OUT_DIR NAME LESSON [FLAGS...]
set -euo pipefail
build=$1 golden=$2 out=$3 name=$4 lesson=$5
shift 5
mkdir -p "$out"
png="$out/$name.window.png"
log="$out/$name.window.log"
rm -f "$png"
fail() { echo "FAIL $name (window): $*"; cat "$log"; exit 1; }
command -v xvfb-run >/dev/null || { echo "FAIL: xvfb-run is missing (scripts/install-deps.sh installs it)"; exit 1; }

frames=()
[[ " $* " == *" --frames "* ]] || frames=(--frames 1)  # headless runs one frame unless told
export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
rc=0
# 1/60 to 17 digits: the same double as the headless default.
timeout 300 xvfb-run -a -s "-screen 0 1280x1024x24" \
  "$build/$lesson/$lesson" --backend window --ui off --msaa 0 --size 512x384 --dt 0.016666666666666666 "${frames[@]}" \
  --verbose --screenshot "$png" "$@" >"$log" 2>&1 || rc=$?
[ "$rc" -eq 0 ] || fail "exit status $rc"
grep -q '^backend: window' "$log" || fail "not the window backend"
grep -q '^renderer: llvmpipe' "$log" || fail "did not render on llvmpipe"
! grep -q 'GL error in' "$log" || fail "GL errors"
[ -s "$png" ] || fail "no screenshot written"
if [[ " $* " =~ " --msaa "[1-9] ]]; then
  # A window's samples sit elsewhere in the pixel than an offscreen renderbuffer's: an edge pixel
  # may differ by one sample of four (64/255), and only edge pixels may differ at all. Measured
  # (tutorial04_colored_cube-msaa4): max 61/255, 589 pixels over 8/255; without MSAA the base
  # differs from the golden in 1317, so the budget of 900 still fails a window that ignored --msaa.
  "$build/tools/imgdiff" "$golden/$name.png" "$png" --tolerance 64 --max-pixels 0
  "$build/tools/imgdiff" "$golden/$name.png" "$png" --tolerance 8 --max-pixels 900 --diff "$out/$name.window.diff.png"
else
  # The window's comparison: its tolerance and budget measured, in common/framework/image.hpp.
  "$build/tools/imgdiff" "$golden/$name.png" "$png" --golden-window --diff "$out/$name.window.diff.png"
fi
# And nearer its own golden than its base's: a window that ignored a flag whose effect is within
# the budget above (early-bail, --cull back) still fails here.
"$build/tools/nearer_than_base" "$golden/../.." "$build" "$name" "$png"
