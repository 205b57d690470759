#!/usr/bin/env bash
# `vibropiston view --script` under its own Xvfb, read through --readouts-log: after the heavy
# preset no readout appears before its transient has passed; after the equilibrium preset
# T_P/T_L is within 3 standard errors of 1 once its error is shown (after some thousand collisions
# per particle: the speed is raised to 200 x 1.5^6, capped at 2000 per second); each preset's view takes
# its own scale in its first frame (a new scene, not a slider's change that the view follows).
# Then every preset after every other (the 20 ordered pairs): the new scale in the first frame.
# Usage: viewer_presets_test.sh VIBROPISTON. Exit 77 (skipped) without Xvfb or python3.
set -euo pipefail
bin=$1
for tool in Xvfb python3; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool not installed"; exit 77; }
done
tmp=$(mktemp -d)
xvfb=""
trap '[ -n "$xvfb" ] && kill "$xvfb" 2>/dev/null; rm -rf "$tmp"' EXIT
. "$(dirname "$0")/xvfb.sh"
start_xvfb 500

cat > "$tmp/script.txt" <<SCRIPT
at 5 preset heavy
at 200 preset equilibrium
at 201 key plus
at 202 key plus
at 203 key plus
at 204 key plus
at 205 key plus
at 206 key plus
at 1100 quit
SCRIPT
"$bin" view --size 960x540 --tau-per-second 200 --script "$tmp/script.txt" --readouts-log "$tmp/readouts.jsonl" \
  --readouts-csv "$tmp/readouts.csv" --exit-after-frames 3000 >"$tmp/viewer.log" 2>&1 || { cat "$tmp/viewer.log"; exit 1; }
python3 - "$tmp/readouts.jsonl" "$tmp/readouts.csv" <<'PY'
import csv, json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
# the CSV beside the log: a row whenever the time moved, the same numbers as the log's
rows = list(csv.DictReader(open(sys.argv[2])))
assert rows and list(rows[0])[:3] == ["tau", "z_star", "L_star"], f"readouts CSV: columns {list(rows[0])[:3]}"
last = rows[-1]
logged = [l for l in lines if l["tau"] == float(last["tau"])][-1]
for key in ("L_star", "L_star_error", "tp_over_tl", "tp_over_tl_error"):
    csv_value = float(last[key]) if last[key] else None
    assert csv_value == logged[key], f"readouts CSV: {key} {csv_value} against the log's {logged[key]}"
print(f"readouts CSV: {len(rows)} rows, the last equal to the log's line at tau {logged['tau']:.0f}")
heavy = [l for l in lines if 5 <= l["frame"] < 200]
equilibrium = [l for l in lines if l["frame"] >= 200]
assert heavy[0]["scene"]["mass_ratio"] == 150 and heavy[0]["settling"], "heavy: not settling after the preset"
end = heavy[0]["tau"] + heavy[0]["settling_left"]
early = [l for l in heavy if l["L_star"] is not None and (l["settling"] or l["tau"] < end)]
shown = [l for l in heavy if l["L_star"] is not None]
print(f"heavy: transient to tau {end:.0f}; readouts from tau {shown[0]['tau']:.0f}; {len(early)} shown early")
assert not early and shown, "heavy: readouts shown before the transient had passed"
# the whole-column view's top right after each preset: within a factor of the new piston's height
for name, part in (("heavy", heavy), ("equilibrium", equilibrium)):
    first = part[0]
    ratio = first["column_top"] / first["piston_z"]
    print(f"{name}: first frame's column top {ratio:.2f} times the piston's height")
    assert 1 <= ratio < 1.5, f"{name}: the view kept the previous scene's scale ({ratio:.1f} x the piston's height)"
last = equilibrium[-1]
assert last["scene"]["wall"] == "thermal", "equilibrium: not the thermal wall"
r, e = last["tp_over_tl"], last["tp_over_tl_error"]
assert r is not None and e is not None, "equilibrium: no T_P/T_L with an error by the end"
print(f"equilibrium: T_P/T_L = {r:.3f} +- {e:.3f} at tau {last['tau']:.0f} ({(r - 1) / e:+.1f} SE)")
assert abs(r - 1) < 3 * e, "equilibrium: T_P/T_L not within 3 SE of 1"
PY

# Every preset after every other (all 20 ordered pairs, 6 frames each): the first frame after
# each switch has the new scene's scale (the whole-column view's top within 1 to 1.5 times the
# piston's height).
python3 - "$tmp/order.txt" <<'PY'
import sys
presets = ["default", "light", "heavy", "dense", "equilibrium"]
# an Euler circuit of the complete digraph (Hierholzer): every ordered pair once, from default
pairs = {(a, b) for a in presets for b in presets if a != b}
circuit = []
def walk(at):
    for b in presets:
        if (at, b) in pairs:
            pairs.remove((at, b))
            walk(b)
    circuit.append(at)
walk("default")
seq = circuit[::-1]
with open(sys.argv[1], "w") as f:
    for k, name in enumerate(seq[1:]):
        f.write(f"at {6 * (k + 1)} preset {name}\n")
    f.write(f"at {6 * len(seq) + 2} quit\n")
PY
"$bin" view --size 640x360 --script "$tmp/order.txt" --readouts-log "$tmp/order.jsonl" --exit-after-frames 1000 \
  >"$tmp/viewer.log" 2>&1 || { cat "$tmp/viewer.log"; exit 1; }
python3 - "$tmp/order.txt" "$tmp/order.jsonl" <<'PY'
import json, sys
switches = [(int(l.split()[1]), l.split()[3]) for l in open(sys.argv[1]) if " preset " in l]
lines = {l["frame"]: l for l in map(json.loads, open(sys.argv[2]))}
pairs, previous = set(), "default"
for frame, name in switches:
    first = lines[frame]
    ratio = first["column_top"] / first["piston_z"]
    assert 1 <= ratio < 1.5, f"{previous} -> {name}: the first frame kept another scale ({ratio:.2f} x the piston's height)"
    pairs.add((previous, name))
    previous = name
assert len(pairs) == 20, f"only {len(pairs)} of the 20 ordered pairs switched"
print(f"every preset after every other ({len(pairs)} switches): the first frame's scale is the new scene's")
PY
