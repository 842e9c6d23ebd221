#!/usr/bin/env bash
# Builds the libFuzzer targets (CMake preset `fuzz`, clang, ASan + UBSan) and runs every tests/fuzz/*_fuzz.cpp
# target for SECONDS each (default 60). Seeds: tests/fuzz/corpus/<target>/ (read only); the growing corpus and
# any crash files go to build-fuzz/corpus/<target>/ and build-fuzz/crashes/<target>/.
# Usage: scripts/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
targets=()
for src in tests/fuzz/*_fuzz.cpp; do targets+=("$(basename "$src" .cpp)"); done
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j"$(nproc)" --target "${targets[@]}"
status=0
for name in "${targets[@]}"; do
  work=build-fuzz/corpus/$name
  crashes=build-fuzz/crashes/$name
  mkdir -p "$work" "$crashes"
  dict=()
  if [ -f "tests/fuzz/$name.dict" ]; then dict=(-dict="tests/fuzz/$name.dict"); fi
  echo "== $name: $seconds s"
  if ! "build-fuzz/tests/fuzz/$name" "${dict[@]}" -max_total_time="$seconds" -max_len=8192 -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/" "$work" "tests/fuzz/corpus/$name"; then
    echo "== $name FAILED: see $crashes/" >&2
    status=1
  fi
done
exit $status
