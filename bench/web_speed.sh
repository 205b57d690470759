#!/usr/bin/env bash
# The browser demo's speed against the native build's, in one script (this machine is shared
# and noisy: alternating rounds, medians, a ratio). Appends to bench/results/web_speed.csv.
#   bench/web_speed.sh [BUILD_DIR] [ROUNDS]     (BUILD_DIR: a native build with the web site)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}" rounds="${2:-5}"
out=$(node "$root/bench/web_speed.mjs" "$build/web/site-test" "$build/bench/vibropiston_bench_engine_rate" "$rounds" | tee /dev/stderr)
csv="$root/bench/results/web_speed.csv"
[ -f "$csv" ] || echo "date,revision,native_collisions_per_s,browser_collisions_per_s,ratio,page_frames_per_s" > "$csv"
echo "$(date -u +%F),$(git -C "$root" rev-parse --short HEAD),$(echo "$out" | grep '^csv,' | cut -d, -f2-)" >> "$csv"
