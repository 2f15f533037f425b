#!/usr/bin/env bash
# One render test: runs a lesson headless on llvmpipe, checks its exit status, that it ran on
# llvmpipe with zero GL errors and wrote a PNG, and compares the PNG with the golden.
# usage: render_test.sh BUILD_DIR GOLDEN_DIR OUT_DIR NAME BACKEND LESSON [FLAGS...]
set -euo pipefail
build=$1 golden=$2 out=$3 name=$4 backend=$5 lesson=$6
shift 6
mkdir -p "$out"
png="$out/$name.$backend.png"
log="$out/$name.$backend.log"
rm -f "$png"
fail() { echo "FAIL $name ($backend): $*"; cat "$log"; exit 1; }

export LIBGL_ALWAYS_SOFTWARE=1 GALLIUM_DRIVER=llvmpipe
rc=0
timeout 300 "$build/$lesson/$lesson" --backend "$backend" --size 512x384 --verbose --screenshot "$png" "$@" \
  >"$log" 2>&1 || rc=$?
[ "$rc" -eq 0 ] || fail "exit status $rc"
grep -q '^renderer: llvmpipe' "$log" || fail "did not render on llvmpipe"
! grep -q 'GL error in' "$log" || fail "GL errors"
[ -s "$png" ] || fail "no screenshot written"
[ -f "$golden/$name.png" ] || fail "no golden $golden/$name.png (scripts/render-goldens.sh makes it)"
# The golden comparison: tolerance and budget measured, in common/framework/image.hpp (kGolden*).
"$build/tools/imgdiff" "$golden/$name.png" "$png" --golden --diff "$out/$name.$backend.diff.png"
