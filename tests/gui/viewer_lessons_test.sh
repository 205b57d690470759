#!/usr/bin/env bash
# Every lesson played through by `vibropiston view --lesson N --lesson-autoplay 0` under its
# own Xvfb (fast: --tau-per-second 6000, lesson 1 at 2000), read through --readouts-log: each step is shown in
# order, its answer only once it has run, and every claim a step makes holds within its
# errors when its answer shows; the viewer quits after the last step.
# Usage: viewer_lessons_test.sh VIBROPISTON [LESSON...]. Exit 77 (skipped) without Xvfb or python3.
set -euo pipefail
bin=$1
shift
lessons=("$@")
[ ${#lessons[@]} -gt 0 ] || lessons=(1 2 3 4 5)
for tool in Xvfb python3; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool not installed"; exit 77; }
done
tmp=$(mktemp -d)
xvfb=""
trap '[ -n "$xvfb" ] && kill "$xvfb" 2>/dev/null; rm -rf "$tmp"' EXIT
. "$(dirname "$0")/xvfb.sh"
start_xvfb 700
for lesson in "${lessons[@]}"; do
  # lesson 1 at the controls' fastest pace: its force balance's error needs 50 frames
  pace=6000
  [ "$lesson" = 1 ] && pace=2000
  "$bin" view --size 640x360 --tau-per-second "$pace" --lesson "$lesson" --lesson-autoplay 0 \
    --readouts-log "$tmp/readouts.jsonl" --exit-after-frames 200000 >"$tmp/viewer.log" 2>&1 ||
    { cat "$tmp/viewer.log"; exit 1; }
  python3 - "$tmp/readouts.jsonl" "$lesson" <<'PY'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
lesson = int(sys.argv[2])
steps = [l["lesson"] for l in lines]
assert all(s["lesson"] == lesson for s in steps), "another lesson in the log"
seen = []
for s in steps:
    if not seen or seen[-1] != s["step"]:
        seen.append(s["step"])
    assert (s["answer"] is None) != s["done"], f"step {s['step']}: an answer before the step had run"
total = steps[0]["steps"]
assert seen == list(range(1, total + 1)), f"steps shown {seen}, not 1 to {total} in order"
for k in range(1, total + 1):
    last = [s for s in steps if s["step"] == k][-1]
    assert last["done"], f"step {k} never done"
    c = last["check"]
    if "claim" in c:
        assert c["holds"] is True, f"lesson {lesson} step {k}: '{c['claim']}' does not hold: {c}"
        print(f"lesson {lesson} step {k}: {c['value']:.5g} +- {c['error']:.2g}: {c['claim']}: holds")
print(f"lesson {lesson}: {total} steps played in {len(lines)} frames")
PY
done
