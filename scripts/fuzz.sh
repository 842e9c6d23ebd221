#!/usr/bin/env bash
# Builds the libFuzzer targets and runs each tests/fuzz/*_fuzz.cpp target (or only the TARGETs given) for SECONDS
# each (default 60). BUILD is $MODEMORPH_FUZZ_BUILD or build-fuzz: a missing build-fuzz is configured with the
# preset `fuzz` (clang, -O2, ASan + UBSan); CI uses build-asan (preset asan, -O1), whose tree holds the same
# targets. Seeds: tests/fuzz/corpus/<target>/ (read only); the growing corpus, crash files and libFuzzer's log go
# to BUILD/corpus/<target>/, BUILD/crashes/<target>/ and BUILD/fuzz-logs/<target>.log. A summary table at the end
# gives each target's executions (stat::number_of_executed_units) and coverage; any crash, sanitizer report, leak,
# timeout (10 s per input) or out-of-memory (2 GB) fails the run and prints the end of that target's log.
# Targets run MODEMORPH_FUZZ_JOBS at a time (default: one per core).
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
mkdir -p "$build/fuzz-logs"
# Targets run side by side, MODEMORPH_FUZZ_JOBS at a time (default: the number of cores); each is one process
# on one core for the full SECONDS, so running them together only shortens the wall time.
parallel=${MODEMORPH_FUZZ_JOBS:-$(nproc)}
run_one() {
  local name=$1 work=$build/corpus/$1 crashes=$build/crashes/$1 log=$build/fuzz-logs/$1.log
  local dict=()
  mkdir -p "$work" "$crashes"
  if [ -f "tests/fuzz/$name.dict" ]; then dict=(-dict="tests/fuzz/$name.dict"); fi
  if "$build/tests/fuzz/$name" "${dict[@]}" -max_total_time="$seconds" -max_len=8192 -timeout=10 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$crashes/" "$work" "tests/fuzz/corpus/$name" \
      >"$log" 2>&1; then
    echo ok >"$log.result"
  else
    echo FAILED >"$log.result"
  fi
}
for name in "${targets[@]}"; do
  rm -f "$build/fuzz-logs/$name.log.result"
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n || true; done
  echo "== $name: $seconds s (log $build/fuzz-logs/$name.log)"
  run_one "$name" &
done
wait
status=0
summary=()
for name in "${targets[@]}"; do
  log=$build/fuzz-logs/$name.log
  result=$(cat "$log.result" 2>/dev/null || echo FAILED)
  if [ "$result" != ok ]; then
    status=1
    tail -n 60 "$log" >&2
    echo "== $name FAILED: the input is in $build/crashes/$name/, the log in $log" >&2
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  cov=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -n 1 || true)
  summary+=("$(printf '%-16s %-7s %10s executions  %s' "$name" "$result" "${runs:-?}" "${cov:-}")")
done
echo "== fuzz summary ($seconds s per target, $parallel at a time, build $build)"
printf '%s\n' "${summary[@]}"
exit $status
