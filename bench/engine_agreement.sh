#!/usr/bin/env bash
# The statistics of two engines side by side (issue 28: a change of the trajectories must leave
# the physics within errors), in one script: builds BASE's `vibropiston` (core only) in a
# worktree, then runs the default scene for seeds 1..K with both, alternating, and the bulk box
# of 10^5 disks at packing fractions 0.1 and 0.3 with this build. Prints, for L*, sigma*_Z,
# <ell^3> and T_P/T_L, each engine's mean over the seeds with its standard error (from the
# runs' own errors and from the seeds' scatter) and the difference in combined standard
# errors; and the bulk boxes' compressibility factor against Henderson's equation of state.
#
#   bench/engine_agreement.sh [-s "KEY=VALUE ..."] [-B] BASE [K] [BUILD_DIR]
#
# K default 8; BUILD_DIR default build. -s: the seeded runs' scene changed from the default
# scene by these keys (e.g. -s "n=16800 width=2800 transient=1000 duration=1000 trajectories=2",
# a column 40 default columns wide, whose grid has 2D cells);
# -B: without the bulk boxes. Writes bench/results/engine_agreement.txt (with -s,
# bench/results/engine_agreement_<KEYS>.txt).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
sets=""
bulk=1
while [ $# -gt 0 ]; do
  case "$1" in
    -s) sets=$2; shift 2 ;;
    -B) bulk=0; shift ;;
    -h|--help) sed -n 2,16p "$0"; exit 0 ;;
    *) break ;;
  esac
done
set_args=()
for kv in $sets; do set_args+=(--set "$kv"); done
out="$root/bench/results/engine_agreement.txt"
[ -n "$sets" ] && out="$root/bench/results/engine_agreement_$(echo "$sets" | tr ' =' '_-').txt"
base=${1:?give a base revision}
base=$(git -C "$root" rev-parse --short "$base" 2>/dev/null) || { echo "engine_agreement.sh: unknown revision '$1'" >&2; exit 2; }
seeds=${2:-8}
build=${3:-$root/build}
new_bin="$build/app/vibropiston"
[ -x "$new_bin" ] || { echo "engine_agreement.sh: no $new_bin (build first)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'git -C "$root" worktree remove --force "$tmp/base" >/dev/null 2>&1 || true; rm -rf "$tmp"' EXIT
git -C "$root" worktree add --detach "$tmp/base" "$base" > /dev/null 2>&1 ||
  { echo "engine_agreement.sh: unknown revision '$base'" >&2; exit 2; }
cmake -S "$tmp/base" -B "$tmp/base/build" -DCMAKE_BUILD_TYPE=Release -DVIBROPISTON_BUILD_RENDER=OFF > "$tmp/cmake.log" 2>&1
cmake --build "$tmp/base/build" -j2 --target vibropiston > "$tmp/build.log" 2>&1 || { cat "$tmp/build.log" >&2; exit 1; }
base_bin="$tmp/base/build/app/vibropiston"
for s in $(seq 1 "$seeds"); do
  for side in base new; do
    bin=$base_bin; [ $side = new ] && bin=$new_bin
    "$bin" run --quiet "${set_args[@]}" --set seed="$s" --out "$tmp/$side/$s" > /dev/null
  done
  echo "seed $s of $seeds done" >&2
done
phis="0.1 0.3"
[ "$bulk" = 1 ] || phis=""
for phi in $phis; do
  side=$(python3 -c "import math; print(math.sqrt(1e5 * math.pi / 4 / $phi))")
  for engine in base new; do
    bin=$base_bin; [ $engine = new ] && bin=$new_bin
    "$bin" run --quiet --set wall=periodic --set alpha=1 --set n=100000 --set width="$side" --set height="$side" \
      --set transient=5 --set duration=40 --out "$tmp/bulk-$engine/$phi" > /dev/null
  done
  echo "bulk box at packing fraction $phi done" >&2
done
python3 - "$tmp" "$seeds" "$base" "$sets" "$bulk" <<'PY' | tee "$out"
import json, math, statistics, sys
tmp, seeds, base, sets, bulk = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5] == "1"
def get(j, path):
    for p in path: j = j[p]
    return j["value"], j["error"]
quantities = {"L*": ("scaled", "L_star"), "sigma*_Z": ("scaled", "sigma_star"), "<ell^3>": ("piston", "ell3"),
              "T_P/T_L": ("gas", "T_P_over_T_L")}
scene = f"the default scene with {sets}" if sets else "default scene"
print(f"{scene}, seeds 1..{seeds}: base {base} against this build (mean over seeds +- SE from the runs' errors; "
      f"SE from the scatter in brackets)")
worst = 0
for name, path in quantities.items():
    row = {}
    for side in ("base", "new"):
        vals = [get(json.load(open(f"{tmp}/{side}/{s}/summary.json")), path) for s in range(1, seeds + 1)]
        mean = sum(v for v, _ in vals) / seeds
        se = math.sqrt(sum(e * e for _, e in vals)) / seeds
        scatter = statistics.stdev([v for v, _ in vals]) / math.sqrt(seeds)
        row[side] = (mean, se, scatter)
    (mb, sb, cb), (mn, sn, cn) = row["base"], row["new"]
    z = (mn - mb) / math.sqrt(sb * sb + sn * sn)
    worst = max(worst, abs(z))
    print(f"  {name:9s} base {mb:.6g} +- {sb:.2g} [{cb:.2g}]   new {mn:.6g} +- {sn:.2g} [{cn:.2g}]   difference {z:+.2f} SE")
print(f"  largest difference {worst:.2f} combined SE: {'within 3' if worst < 3 else 'BEYOND 3'}")
for phi in ("0.1", "0.3") if bulk else ():
    got = {}
    for side in ("base", "new"):
        j = json.load(open(f"{tmp}/bulk-{side}/{phi}/summary.json"))["bulk"]
        got[side] = (j["compressibility_factor"]["value"], j["compressibility_factor"]["error"], j["henderson"])
    (zb, eb, h), (zn, en, _) = got["base"], got["new"]
    print(f"bulk box, 10^5 disks, packing fraction {phi}, duration 40: Z base {zb:.5f} +- {eb:.2g}, new {zn:.5f} +- {en:.2g}"
          f" ({(zn - zb) / math.hypot(eb, en):+.2f} combined SE); Henderson {h:.5f}: base {(zb - h) / eb:+.2f} SE,"
          f" new {(zn - h) / en:+.2f} SE")
PY
