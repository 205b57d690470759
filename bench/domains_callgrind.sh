#!/usr/bin/env bash
# Last-level cache misses per event, sequential against region by region on one thread (issue
# 40, deliverable 5): callgrind's cache simulation (D1 32 KiB 8-way, LL 32 MiB 16-way, 64-byte
# lines) over one stretch of a bulk box (bench/domains_callgrind.cpp, compiled here with the
# project's floating-point flags, -O2 -g), for each cut given. A cut of 1x1 is the sequential
# engine.
#
#   bench/domains_callgrind.sh [N [PHI [TAU [CUT...]]]]   (defaults 10^6, 0.1, 0.3, 1x1 2x1 8x8)
#
# About 5 minutes per cut at 10^6 disks.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
n=${1:-1000000} phi=${2:-0.1} tau=${3:-0.3}
shift $(( $# < 3 ? $# : 3 ))
cuts=("$@")
[ ${#cuts[@]} -gt 0 ] || cuts=(1x1 2x1 8x8)
command -v valgrind > /dev/null || { echo "domains_callgrind.sh: valgrind is not installed" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
g++ -O2 -g -DNDEBUG -std=c++17 -ffp-contract=off -fno-math-errno -I"$root" "$root/bench/domains_callgrind.cpp" \
  "$root"/core/engine/*.cpp -o "$tmp/driver" -lpthread
echo "cut,events,instructions_per_event,ll_misses_per_event,ll_read_misses_per_event,state_hash"
for cut in "${cuts[@]}"; do
  valgrind --tool=callgrind --cache-sim=yes --D1=32768,8,64 --LL=33554432,16,64 --toggle-collect='measured(*' \
    --callgrind-out-file="$tmp/out" "$tmp/driver" "$n" "$phi" "${cut%x*}" "${cut#*x}" "$tau" > "$tmp/log" 2>&1
  python3 - "$tmp/log" "$cut" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
events = int(re.search(r"(\d+) events measured", text).group(1))
state = re.search(r"state hash (\w+)", text).group(1)
num = lambda pattern: int(re.search(pattern, text).group(1).replace(",", ""))
refs = num(r"I\s+refs:\s+([\d,]+)")
misses = re.search(r"LLd misses:\s+([\d,]+)\s+\(\s*([\d,]+) rd", text)
ll, ll_rd = (int(g.replace(",", "")) for g in misses.groups())
print(f"{sys.argv[2]},{events},{refs / events:.0f},{ll / events:.2f},{ll_rd / events:.2f},{state}")
PY
done
