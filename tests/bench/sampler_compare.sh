#!/usr/bin/env bash
# sobol against independent (issue 24's benchmark). First relMSE against time
# (build/release/tests/nefbm_sampler_bench: 16, 64, 256 and 1024 spp each,
# against a 4096-spp sobol reference of other seeds, its own error stated): the
# direct-lit glossy sphere with --max-depth 1 and at full depth, then vases and
# metallic-vases at full depth. Then samples per second of whole renders,
# independent as A and sobol as B through render_ab.sh, on the Cornell box and
# on vases. Prints the ratios; run by hand (it takes several minutes on 2 cores).
#
#   tests/bench/sampler_compare.sh [WIDTH=128 [REFERENCE_SPP=4096 [ROUNDS=5]]]
#   (WIDTH: every scene rendered at this width, its aspect kept)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
width=${1:-128} reference=${2:-4096} rounds=${3:-5}
bench=$root/build/release/tests/nefbm_sampler_bench nefbm=$root/build/release/bin/nefbm
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for run in "glossy-sphere 1" "glossy-sphere 5" "vases 5" "metallic-vases 5"; do
  set -- $run
  "$bench" "$root/configs/scenes/$1.yaml" "$2" "$reference" "$width"
  echo
done

# One binary, two samplers: render_ab.sh takes two programs, so each is a
# wrapper that adds its --sampler.
for s in independent sobol; do
  printf '#!/usr/bin/env bash\nexec "%s" "$@" --sampler %s\n' "$nefbm" "$s" >"$work/nefbm-$s"
  chmod +x "$work/nefbm-$s"
done
for scene in cornell vases; do
  echo "samples/s, A = independent, B = sobol:"
  "$root/tests/bench/render_ab.sh" "$work/nefbm-independent" "$work/nefbm-sobol" "$root/configs/scenes/$scene.yaml" 16 "$rounds"
done
