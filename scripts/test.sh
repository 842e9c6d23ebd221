#!/usr/bin/env bash
# Builds modemorph and runs every test: ASan + UBSan with -Werror (every test, the header self-containment check),
# then ThreadSanitizer (thread_tests: the core, the background model build job and the DTW inspector's
# BackgroundJob; the rest of the code runs on one thread). CI runs exactly this (through .ci/run): two clean
# builds fit its 30 minutes, three do not.
# Usage: scripts/test.sh [--release] [--no-sanitize]
#   --release      also (first) the Release build with -Werror (preset ci) and every test in it, benchmarks built
#   --no-sanitize  only the Release build and its tests
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
release=0
sanitize=1
for arg in "$@"; do
  case "$arg" in
    --release) release=1 ;;
    --no-sanitize) release=1; sanitize=0 ;;
    *) echo "scripts/test.sh: unknown option '$arg' (expected --release or --no-sanitize)" >&2; exit 2 ;;
  esac
done
stage() { echo "== $1 ($(date +%T))"; }
if [ "$release" = 1 ]; then
  stage "ci: Release -Werror"
  cmake --preset ci
  cmake --build --preset ci -j"$jobs"
  ctest --preset ci -j"$jobs"
fi
if [ "$sanitize" = 1 ]; then
  stage "asan: ASan + UBSan, -Werror"
  cmake --preset asan
  cmake --build --preset asan -j"$jobs"
  ctest --preset asan -j"$jobs"
  stage "tsan: ThreadSanitizer, threaded code"
  cmake --preset tsan
  cmake --build --preset tsan -j"$jobs"
  ctest --preset tsan -j"$jobs"
fi
stage "done"
