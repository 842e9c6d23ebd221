#!/usr/bin/env bash
# Builds the libFuzzer targets (CMake preset `fuzz`, clang, ASan + UBSan) and runs each tests/fuzz/*_fuzz.cpp
# target (or only the TARGETs given) for SECONDS each (default 60). Seeds: tests/fuzz/corpus/<target>/ (read only);
# the growing corpus and any crash files go to BUILD/corpus/<target>/ and BUILD/crashes/<target>/, where BUILD is
# $MODEMORPH_FUZZ_BUILD or build-fuzz. Each run ends with libFuzzer's stats (stat::number_of_executed_units).
# Usage: scripts/fuzz.sh [SECONDS [TARGET...]]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
build=${MODEMORPH_FUZZ_BUILD:-build-fuzz}
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for src in tests/fuzz/*_fuzz.cpp; do targets+=("$(basename "$src" .cpp)"); done
fi
if [ ! -f "$build/CMakeCache.txt" ]; then cmake --preset fuzz -B "$build" >/dev/null; fi
cmake --build "$build" -j"$(nproc)" --target "${targets[@]}"
status=0
for name in "${targets[@]}"; do
  work=$build/corpus/$name
  crashes=$build/crashes/$name
  mkdir -p "$work" "$crashes"
  dict=()
  if [ -f "tests/fuzz/$name.dict" ]; then dict=(-dict="tests/fuzz/$name.dict"); fi
  echo "== $name: $seconds s"
  if ! "$build/tests/fuzz/$name" "${dict[@]}" -max_total_time="$seconds" -max_len=8192 -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/" "$work" "tests/fuzz/corpus/$name"; then
    echo "== $name FAILED: see $crashes/" >&2
    status=1
  fi
done
exit $status
