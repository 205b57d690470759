#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for RUNS inputs
# (default 100000) from a seed corpus of the project's own scenes and plans.
# Usage: tests/fuzz/run.sh [RUNS] [BUILD_DIR]   (longer on demand: tests/fuzz/run.sh 10000000)
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-100000}
build=${2:-build-fuzz}
CXX=clang++ cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVIBROPISTON_FUZZ=ON \
  -DVIBROPISTON_BUILD_RENDER=OFF -DVIBROPISTON_BUILD_TESTS=OFF > "$build.log"
cmake --build "$build" -j"$(nproc)" --target fuzz_scene fuzz_plan fuzz_checkpoint >> "$build.log"
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
mkdir -p "$corpus/scene" "$corpus/plan" "$corpus/checkpoint"
cp assets/scenes/*.toml "$corpus/scene/"
cp assets/plans/*.toml "$corpus/plan/"
printf '\001' > "$corpus/checkpoint/edit"
printf '\000VIBROCKP' > "$corpus/checkpoint/raw"
mkdir -p "$build/artifacts"
# The three targets at once (each fuzzer is one process on one core).
start=$(date +%s)
targets=(scene plan checkpoint) pids=()
for target in "${targets[@]}"; do
  "$build/fuzz_$target" -runs="$runs" -max_len=4096 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/$target-" "$corpus/$target" > "$corpus/$target.log" 2>&1 &
  pids+=($!)
done
failed=0
for k in "${!targets[@]}"; do
  target=${targets[$k]}
  if ! wait "${pids[$k]}"; then
    tail -40 "$corpus/$target.log"
    echo "fuzz_$target FAILED"
    failed=1
    continue
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$corpus/$target.log" | grep -o '[0-9]*$')
  echo "fuzz_$target: $execs inputs by $(($(date +%s) - start)) s, corpus $(ls "$corpus/$target" | wc -l) files, no crash"
done
exit "$failed"
