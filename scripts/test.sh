#!/usr/bin/env bash
# Builds modemorph twice (Release with -Werror, then ASan + UBSan) and runs every test in both.
# Usage: scripts/test.sh [--no-sanitize]
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
cmake --preset ci
cmake --build --preset ci -j"$jobs"
ctest --preset ci -j"$jobs"
if [ "${1:-}" != "--no-sanitize" ]; then
  cmake --preset asan
  cmake --build --preset asan -j"$jobs"
  ctest --preset asan -j"$jobs"
fi
