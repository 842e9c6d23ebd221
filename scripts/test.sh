#!/usr/bin/env bash
# Builds modemorph three times and runs the tests: Release with -Werror (every test), ASan + UBSan (every test),
# ThreadSanitizer (thread_tests: the core and the background model build job the GUI runs its builds on;
# the rest of the code runs on one thread).
# Usage: scripts/test.sh [--no-sanitize]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
stage() { echo "== $1 ($(date +%T))"; }
stage "ci: Release -Werror"
cmake --preset ci
cmake --build --preset ci -j"$jobs"
ctest --preset ci -j"$jobs"
if [ "${1:-}" != "--no-sanitize" ]; then
  stage "asan: ASan + UBSan"
  cmake --preset asan
  cmake --build --preset asan -j"$jobs"
  ctest --preset asan -j"$jobs"
  stage "tsan: ThreadSanitizer, threaded code"
  cmake --preset tsan
  cmake --build --preset tsan -j"$jobs"
  ctest --preset tsan -j"$jobs"
fi
stage "done"
