#!/usr/bin/env bash
# run_fuzz.sh TARGET SEED_DIR [SECONDS]
# Builds TARGET in the `fuzz` preset (clang 14, -fsanitize=fuzzer,address,
# undefined; build/fuzz) and runs it for SECONDS (default 60) on a copy of
# SEED_DIR. Exit 0: no crash, no sanitizer report, no leak; anything else
# fails the ctest that called it (label fuzz). Concurrent callers share the
# build folder under a lock.
set -euo pipefail
target=$1
seeds=$2
secs=${3:-60}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build="$root/build/fuzz"
mkdir -p "$root/build"
log="$root/build/fuzz.$target.build.log"
(
  flock 9
  "$root/toolchain/configure" fuzz >"$log" 2>&1 || { cat "$log" >&2; exit 1; }
  cmake --build "$build" --target "$target" >>"$log" 2>&1 || { cat "$log" >&2; exit 1; }
) 9>"$root/build/fuzz.lock"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus"
if [[ -d "$seeds" ]]; then cp -r "$seeds"/. "$work/corpus/"; fi
cd "$work"
# -timeout: one input taking over 10 s is a hang; -rss_limit_mb bounds memory.
"$build/bin/$target" -max_total_time="$secs" -timeout=10 -rss_limit_mb=2048 \
  -print_final_stats=1 "$work/corpus" 2>&1 | tail -n 60
exit "${PIPESTATUS[0]}"
