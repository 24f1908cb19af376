#!/usr/bin/env bash
# The power of `nefbm compare` on real renders: a Red Dirt sphere on a grey
# floor under a sky and a sphere light (64 x 64, SPP spp), run with the floor's
# albedo 0.5 and seed 1, then with ALBEDO and each seed 2 .. SEEDS + 1; each
# pair compared. Prints per seed whether the image was called changed and
# its largest |T| over the threshold; ALBEDO 0.5 gives null pairs. Run by hand:
#   tests/bench/compare_power.sh [ALBEDO [SPP [SEEDS]]]     # defaults 0.495 64 3 (seconds)
set -euo pipefail
albedo=${1:-0.495}
spp=${2:-64}
seeds=${3:-3}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
nefbm=$root/build/release/bin/nefbm
dir=$(mktemp -d /tmp/nefbm_power.XXXXXX)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
for a in 0.5 "$albedo"; do
  cat >"floor-$a.yaml" <<SCENE
camera: {position: [0, -4, 1], look_at: [0, 0, 0], up: [0, 0, 1], fov_deg: 40}
image: {width: 64, height: 64}
lights: [{type: environment, radiance: [1, 1, 1]}, {type: sphere, center: [2, -2, 3], radius: 0.3, radiance: [30, 30, 30]}]
objects:
  - {type: sphere, center: [0, 0, 0], radius: 1, material: "0221"}
  - {type: quad, corner: [-4, -4, -1], edge_u: [8, 0, 0], edge_v: [0, 8, 0], material: {lambert: [$a, $a, $a]}}
SCENE
done
job() {  # job FILE SEED ALBEDO
  printf 'job: power\nseed: %d\nscenes:\n  - {scene: floor-%s.yaml, name: floor, spp: %d}\n' "$2" "$3" "$spp" >"$1"
}
job a.yaml 1 0.5
"$nefbm" run a.yaml --results res --run-id a >/dev/null 2>&1
for ((s = 2; s < 2 + seeds; ++s)); do
  job b.yaml "$s" "$albedo"
  "$nefbm" run b.yaml --results res --run-id "b$s" >/dev/null 2>&1
  "$nefbm" compare res/power/a "res/power/b$s" --json | python3 -c '
import json, sys
i = json.load(sys.stdin)["images"][0]
print("albedo '"$albedo"', seed '"$s"': changed %s, largest |T| / threshold %.3f" % (i["changed"], i["max_abs_t"] / i["threshold"]))'
done
