#!/usr/bin/env bash
# Regenerates the shipped data-set manifests (assets/datasets/) from the data root's INDEX.tsv with
# `modemorph manifest`, which measures and writes the alignment of each set (--alignment auto).
# Usage: scripts/regenerate-manifests.sh [BUILD_DIR] [OUT_DIR]   (defaults: build-ci, assets/datasets)
set -euo pipefail
cd "$(dirname "$0")/.."
M="${1:-build-ci}/src/app/modemorph"
OUT="${2:-assets/datasets}"
mkdir -p "$OUT"
reach=(--styles grabHighR,depositFloorR)
walks=(--database CMU --subjects 131 --styles mj_start_walk_stop,mj_start_walk_left,mj_start_walk_right --repetitions 2)
"$M" manifest "${reach[@]}" --repetitions 4 --name hdm05-reach -o "$OUT/hdm05-reach.toml"
"$M" manifest "${reach[@]}" --repetitions 4 --name hdm05-reach-quat --representation quaternion \
  -o "$OUT/hdm05-reach-quat.toml"
"$M" manifest "${reach[@]}" --repetitions 6 --allow-missing --name hdm05-reach-sparse -o "$OUT/hdm05-reach-sparse.toml"
"$M" manifest --styles kickLFront1Reps,squat1Reps,grabHighR,depositFloorR --repetitions 3 --name hdm05-classes \
  -o "$OUT/hdm05-classes.toml"
"$M" manifest --styles kickLFront1Reps --repetitions 5 --name hdm05-kick -o "$OUT/hdm05-kick.toml"
"$M" manifest "${walks[@]}" --name cmu-131-walks -o "$OUT/cmu-131-walks.toml"
"$M" manifest "${walks[@]}" --name cmu-131-walks-quat --representation quaternion -o "$OUT/cmu-131-walks-quat.toml"
