#!/usr/bin/env bash
# Builds modemorph and runs every test, the way CI does (through .ci/run), in four stages:
#   asan  clang ASan + UBSan with -Werror (preset asan): every test, the header self-containment check; the same
#         build tree holds the libFuzzer targets (tests/fuzz/*_fuzz.cpp), so fuzzing costs no extra build;
#   fuzz  every fuzz target for FUZZ_SECONDS (30 s) from tests/fuzz/corpus (scripts/fuzz.sh on build-asan); any
#         crash, sanitizer report or hang fails the run;
#   tsan  clang ThreadSanitizer with -Werror (preset tsan): every test again (GL on llvmpipe with LP_NUM_THREADS=0);
#   scalar GCC Release with -Werror and MODEMORPH_SIMD=OFF (preset scalar): no hand-vectorised code at all, every
#         test again; first the tests without the `data` label with the mocap data hidden (they run anywhere),
#         then those with it.
# The three clean builds, the tests and the fuzz runs take about 24 minutes on two cores (1409 s measured from a
# fresh clone); the GCC Release build with the benchmarks is the optional first stage --release.
# Usage: scripts/test.sh [--release] [--no-sanitize] [--no-fuzz] [--no-scalar] [--fuzz-seconds N]
#   --release         also (first) the GCC Release build with -Werror (preset ci), every test, benchmarks built
#   --no-sanitize     the Release build and its tests instead of the asan, fuzz and tsan stages
#   --no-fuzz         skip the fuzz stage (quick local runs)
#   --no-scalar       skip the scalar stage
#   --fuzz-seconds N  run each fuzz target N seconds instead of 30
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
release=0
sanitize=1
fuzz=1
scalar=1
fuzz_seconds=30
while [ $# -gt 0 ]; do
  case "$1" in
    --release) release=1 ;;
    --no-sanitize) release=1; sanitize=0 ;;
    --no-fuzz) fuzz=0 ;;
    --no-scalar) scalar=0 ;;
    --fuzz-seconds)
      fuzz_seconds=${2:-}
      shift || true
      if ! [[ "$fuzz_seconds" =~ ^[0-9]+$ ]]; then
        echo "scripts/test.sh: --fuzz-seconds needs a whole number of seconds" >&2
        exit 2
      fi
      ;;
    *)
      echo "scripts/test.sh: unknown option '$1' (expected --release, --no-sanitize, --no-fuzz, --no-scalar or --fuzz-seconds N)" >&2
      exit 2
      ;;
  esac
  shift
done
start=$(date +%s)
last=$start
stage() {
  local now
  now=$(date +%s)
  echo "== $1 ($(date +%T); previous stage $((now - last)) s, total $((now - start)) s)"
  last=$now
}
if [ "$release" = 1 ]; then
  stage "ci: Release -Werror (GCC)"
  cmake --preset ci
  cmake --build --preset ci -j"$jobs"
  ctest --preset ci -j"$jobs"
fi
if [ "$sanitize" = 1 ]; then
  stage "asan: build, ASan + UBSan, -Werror (clang), tests and fuzz targets"
  cmake --preset asan
  cmake --build --preset asan -j"$jobs"
  stage "asan: tests"
  ctest --preset asan -j"$jobs"
  if [ "$fuzz" = 1 ]; then
    stage "fuzz: every target ${fuzz_seconds} s (build-asan)"
    MODEMORPH_FUZZ_BUILD=build-asan bash scripts/fuzz.sh "$fuzz_seconds"
  fi
  stage "tsan: build, ThreadSanitizer, -Werror (clang)"
  cmake --preset tsan
  cmake --build --preset tsan -j"$jobs"
  stage "tsan: tests"
  ctest --preset tsan -j"$jobs"
fi
if [ "$scalar" = 1 ]; then
  stage "scalar: build, Release -Werror (GCC), MODEMORPH_SIMD=OFF"
  cmake --preset scalar
  cmake --build --preset scalar -j"$jobs"
  stage "scalar: tests without the data label, mocap data hidden"
  MODEMORPH_DATA=/nonexistent ctest --preset scalar -j"$jobs" -LE data
  stage "scalar: tests with the data label"
  ctest --preset scalar -j"$jobs" -L data
fi
stage "done"
