#!/usr/bin/env bash
# Whole-pipeline render speed (simulate, draw, overlay, encode) of the default scene: medians of
# R runs (default 5) of a 10 s movie at 30 frames/s, for 1280x720 H.264, 1280x720 PNG frames
# and 1920x1080 H.264. Writes bench/results/render_speed.csv and prints the table.
# Usage: bench/render_speed.sh [-r RUNS] [extra render args]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=5
if [ "${1:-}" = "-r" ]; then runs=$2; shift 2; fi
bin=${VIBROPISTON:-build/app/vibropiston}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p bench/results
out=bench/results/render_speed.csv
echo "case,size,output,run,frames,seconds,frames_per_second" > "$out"
measure() {  # name size kind
  local name=$1 size=$2 kind=$3
  for r in $(seq 1 "$runs"); do
    rm -rf "$tmp/frames" "$tmp/m.mp4"
    if [ "$kind" = video ]; then target=(--video "$tmp/m.mp4"); else target=(--frames "$tmp/frames"); fi
    line=$("$bin" render --quiet --size "$size" --duration 10 --fps 30 "${target[@]}" "${@:4}" | head -1)
    # "render: 300 frames (1 panel) in 4.9 s, 61.2 frames/s -> ..."
    frames=$(echo "$line" | awk '{print $2}')
    secs=$(echo "$line" | awk '{print $7}')
    fps=$(echo "$line" | awk '{print $9}')
    echo "$name,$size,$kind,$r,$frames,$secs,$fps" >> "$out"
  done
}
measure h264_720p 1280x720 video "$@"
measure png_720p 1280x720 png "$@"
measure h264_1080p 1920x1080 video "$@"
python3 - "$out" <<'PY'
import csv, statistics, sys
rows = list(csv.DictReader(open(sys.argv[1])))
print(f"{'case':12s} {'size':>10s} {'median frames/s':>16s} {'runs':>30s}")
for case in dict.fromkeys(r["case"] for r in rows):
    f = [float(r["frames_per_second"]) for r in rows if r["case"] == case]
    size = next(r["size"] for r in rows if r["case"] == case)
    print(f"{case:12s} {size:>10s} {statistics.median(f):16.1f} {' '.join(f'{x:.1f}' for x in f):>30s}")
PY
