#!/usr/bin/env bash
# Builds the Release preset and runs every benchmark (bench/*_bench.cpp), one after the other.
# Each benchmark reports its figure beside a baseline measured in the same run (see README, "Measured results").
# Usage: scripts/bench.sh [filter-regex]   e.g. scripts/bench.sh dtw
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release >/dev/null
cmake --build --preset release -j"$(nproc)"
mkdir -p build/bench-results
for b in build/bench/*_bench; do
  name=$(basename "$b")
  if [ -n "${1:-}" ] && ! [[ "$name" =~ $1 ]]; then continue; fi
  echo "== $name"
  "$b" --benchmark_out="build/bench-results/$name.json" --benchmark_out_format=json
done
