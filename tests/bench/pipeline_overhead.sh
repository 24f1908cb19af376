#!/usr/bin/env bash
# Issue 5's two figures, each as whole processes side by side:
#  1. the flow graph's overhead: a job of 1000 tiny tiles (a 40 x 25 image,
#     tile size 1, 2048 samples a pixel) against the same renders in nefbm
#     render's plain loop over tiles;
#  2. a warm rerun of jobs/nightly-catalog.yaml against its cold run.
# Usage: tests/bench/pipeline_overhead.sh [REPETITIONS=5] [--skip-nightly]
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
REPS=${1:-5}
"$ROOT/nefbm" --help >/dev/null  # builds if needed
BIN="$ROOT/build/release/bin/nefbm"
WORK=$(mktemp -d /tmp/nefbm_overhead.XXXXXX)
trap 'rm -rf "$WORK"' EXIT

cat >"$WORK/tiny.yaml" <<SCENE
camera: {position: [0, -4, 0], look_at: [0, 0, 0], fov_deg: 40}
image: {width: 40, height: 25}
lights: [{type: environment, radiance: [1, 1, 1]}]
objects: [{type: sphere, center: [0, 0, 0], radius: 1, material: {lambert: [0.5, 0.5, 0.5]}}]
SCENE
cat >"$WORK/tiny-job.yaml" <<JOB
job: tiny
scenes:
  - scene: tiny.yaml
    spp: 2048
    max_depth: 3
    tile: 1
JOB

now() { date +%s.%N; }
median() { python3 -c 'import sys,statistics; print(statistics.median(float(x) for x in sys.argv[1:]))' "$@"; }

graph=() loop=()
for ((i = 0; i < REPS; ++i)); do
  t0=$(now); "$BIN" --results "$WORK/r$i" run "$WORK/tiny-job.yaml" --run-id x --threads 2 2>/dev/null; t1=$(now)
  "$BIN" --results "$WORK/r$i" render "$WORK/tiny.yaml" --spp 2048 --max-depth 3 --tile 1 --threads 2 --out "$WORK/r$i/loop.exr" >/dev/null; t2=$(now)
  graph+=("$(python3 -c "print($t1 - $t0)")"); loop+=("$(python3 -c "print($t2 - $t1)")")
done
g=$(median "${graph[@]}"); l=$(median "${loop[@]}")
echo "1000 tiles: flow graph run (tiles checkpointed) median $g s; plain loop (nefbm render) median $l s"
python3 -c "print('ratio: %.3f  (graph / loop; overhead %.1f%%)' % ($g / $l, 100 * ($g / $l - 1)))"

[ "${2:-}" = "--skip-nightly" ] && exit 0
t0=$(now); "$BIN" --results "$WORK/n" run "$ROOT/jobs/nightly-catalog.yaml" --run-id cold --threads 2 2>/dev/null; t1=$(now)
cold=$(python3 -c "print($t1 - $t0)")
warm=()
for ((i = 0; i < REPS; ++i)); do
  t0=$(now); "$BIN" --results "$WORK/n" run "$ROOT/jobs/nightly-catalog.yaml" --run-id warm$i --threads 2 2>/dev/null; t1=$(now)
  warm+=("$(python3 -c "print($t1 - $t0)")")
done
w=$(median "${warm[@]}")
echo "nightly-catalog: cold run $cold s; warm rerun median $w s"
python3 -c "print('ratio: %.3f  (warm / cold)' % ($w / $cold))"
