#!/usr/bin/env bash
# The false-alarm rate of `nefbm compare` on real renders: one job of PAIRS
# small scenes (Red Dirt on a grey floor under a sky, 24 x 24, SPP spp, each
# scene's field of view a little different so that no two share tiles) run
# twice with two seeds, and the two runs compared: each scene is a null pair.
# Prints how many images were called changed and the largest |T| over its
# threshold. Run by hand:
#   tests/bench/compare_null_rate.sh [PAIRS [SPP]]     # defaults 1000 8 (a minute or two on 2 cores)
set -euo pipefail
pairs=${1:-1000}
spp=${2:-8}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
nefbm=$root/build/release/bin/nefbm
dir=$(mktemp -d /tmp/nefbm_null_rate.XXXXXX)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
scenes=""
for ((i = 0; i < pairs; ++i)); do
  cat >"s$i.yaml" <<SCENE
camera: {position: [0, -4, 1], look_at: [0, 0, 0], up: [0, 0, 1], fov_deg: $(printf '%d.%04d' 40 "$i")}
image: {width: 24, height: 24}
lights: [{type: environment, radiance: [1, 1, 1]}]
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: "0221"}
  - {type: quad, corner: [-4, -4, -1], edge_u: [8, 0, 0], edge_v: [0, 8, 0], material: {lambert: [0.5, 0.5, 0.5]}}
SCENE
  scenes+="  - scene: s$i.yaml"$'\n'"    spp: $spp"$'\n'"    tile: 8"$'\n'
done
for s in 1 2; do
  printf 'job: nullpairs\nseed: %d\nscenes:\n%s' "$s" "$scenes" >job.yaml
  "$nefbm" run job.yaml --results res --run-id "r$s" >/dev/null 2>&1
done
"$nefbm" compare res/nullpairs/r1 res/nullpairs/r2 --json | python3 -c '
import json, sys
j = json.load(sys.stdin)
images = j["images"]
changed = sum(i["changed"] for i in images)
worst = max(i["max_abs_t"] / i["threshold"] for i in images)
print(f"{len(images)} null pairs at '"$spp"' spp: {changed} called changed; largest |T| / threshold {worst:.3f}")'
