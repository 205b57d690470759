#!/usr/bin/env bash
# GUI test of `vibropiston view` under its own Xvfb, with real X input from xdotool and a
# script: a key press pauses (the view stops changing), a click on the Resume button resumes
# it, and a heavier piston (set by the script) sinks lower in the whole-column view.
# Usage: viewer_test.sh VIBROPISTON IMAGE_CHECK. Exit 77 (skipped) without Xvfb or xdotool.
set -euo pipefail
bin=$1
check=$2
for tool in Xvfb xdotool; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool not installed"; exit 77; }
done
tmp=$(mktemp -d)
xvfb=""
viewer=""
cleanup() {
  [ -n "$viewer" ] && kill "$viewer" 2>/dev/null || true
  [ -n "$xvfb" ] && kill "$xvfb" 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
. "$(dirname "$0")/xvfb.sh"
start_xvfb 200
for _ in $(seq 1 100); do xdotool getdisplaygeometry >/dev/null 2>&1 && break; sleep 0.1; done  # and takes input

cat > "$tmp/script.txt" <<SCRIPT
# frames: the key press (xdotool) comes right after start; screenshots while paused
at 200 screenshot $tmp/paused1.png
at 230 screenshot $tmp/paused2.png
at 600 screenshot $tmp/resumed.png
at 610 set mass_ratio 1000
at 1100 screenshot $tmp/heavy.png
at 1110 quit
SCRIPT
"$bin" view --size 1280x720 --script "$tmp/script.txt" --layout-file "$tmp/layout.json" \
  --exit-after-frames 3000 >"$tmp/viewer.log" 2>&1 &
viewer=$!
wait_for() { for _ in $(seq 1 600); do [ -e "$1" ] && return 0; sleep 0.05; done; echo "timed out waiting for $1"; cat "$tmp/viewer.log"; exit 1; }
wait_for "$tmp/layout.json"
sleep 0.3
window=$(xdotool search --name vibropiston | head -1)
xdotool windowfocus --sync "$window" 2>/dev/null || true
xdotool key --window "$window" space   # real X input: pause
wait_for "$tmp/paused2.png"
sleep 0.2
# the simulation view (left 60% of the window) did not change while paused
"$check" same "$tmp/paused1.png" "$tmp/paused2.png" 0 0 760 720 || { echo "FAIL: view changed while paused"; exit 1; }
# click the Resume button where the viewer says it is
read -r x y < <(sed -E 's/.*"pause":\[([0-9.]+),([0-9.]+),([0-9.]+),([0-9.]+)\].*/\1 \2 \3 \4/' "$tmp/layout.json" |
  awk '{printf "%d %d\n", ($1 + $3) / 2, ($2 + $4) / 2}')
xdotool mousemove --window "$window" "$x" "$y" click 1
wait_for "$tmp/heavy.png"
wait "$viewer"
viewer=""
"$check" differ "$tmp/paused2.png" "$tmp/resumed.png" 0 0 760 720 || { echo "FAIL: the click did not resume"; exit 1; }
before=$("$check" piston-row "$tmp/resumed.png" 0 60)
after=$("$check" piston-row "$tmp/heavy.png" 0 60)
echo "piston row in the whole-column view: $before at M/m = 60, $after at M/m = 1000"
[ "$after" -gt "$before" ] || { echo "FAIL: the heavier piston did not sink"; exit 1; }

# a scripted session moving every slider through its range, the engine validated every frame
{
  frame=10
  for v in 0.5 0.6 0.7 0.8 0.9 0.95 1; do echo "at $frame set alpha $v"; frame=$((frame + 15)); done
  for v in 0.5 0.7 0.9 1; do echo "at $frame set alpha_p $v"; frame=$((frame + 15)); done
  for v in 1 3 10 30 100 300 1000 60; do echo "at $frame set mass_ratio $v"; frame=$((frame + 15)); done
  for v in 1 3 10 30 100 200 40; do echo "at $frame set v_wall $v"; frame=$((frame + 15)); done
  for v in 0.1 0.3 1 3 10 1; do echo "at $frame set gravity $v"; frame=$((frame + 15)); done
  echo "at $frame preset equilibrium"; frame=$((frame + 15))
  echo "at $frame set mass_ratio 1000"; frame=$((frame + 15))
  echo "at $frame quit"
} > "$tmp/sliders.txt"
"$bin" view --size 800x600 --validate --script "$tmp/sliders.txt" --tau-per-second 500 >"$tmp/sliders.log" 2>&1 ||
  { echo "FAIL: the engine broke an invariant while the sliders moved"; cat "$tmp/sliders.log"; exit 1; }
echo "every slider through its range: validate() held at every frame ($(tail -1 "$tmp/sliders.log"))"
echo "viewer GUI test passed"
