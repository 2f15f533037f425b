#!/usr/bin/env bash
# Runs one fuzz target for a bounded number of inputs: first over the kept regression inputs
# (every crash ever found), then fuzzing from a corpus seeded with assetgen's files.
# usage: run_fuzzer.sh FUZZER RUNS REGRESSION_DIR SEED_FILE...
set -euo pipefail
fuzzer=$1 runs=$2 regressions=$3
shift 3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$work/seeds"
for seed in "$@"; do [ -f "$seed" ] && cp "$seed" "$work/seeds/"; done
mapfile -t kept < <(find "$regressions" -type f ! -name '.*' 2>/dev/null | sort)
if [ ${#kept[@]} -gt 0 ]; then
  echo "run_fuzzer: replaying ${#kept[@]} regression input(s)"
  "$fuzzer" "${kept[@]}"
fi
echo "run_fuzzer: $runs runs from $(ls "$work/seeds" | wc -l) seed file(s)"
"$fuzzer" -runs="$runs" -max_len=65536 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  "$work/corpus" "$work/seeds"
