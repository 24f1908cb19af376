#!/usr/bin/env bash
# Two nefbm binaries rendering the same scene side by side: samples per second
# of the render loop (render --json's samples_per_s, after the tables and the
# BVH), in ABBA order so that a drift of the machine's speed falls on both.
# Prints each binary's median, the median of the per-round ratios B / A and
# an interval for it. Run a binary against itself to see the noise floor
# (vases, 16 spp, 15 rounds: 0.990 to 1.010 on a 2-core machine).
#
#   tests/bench/render_ab.sh OLD_NEFBM NEW_NEFBM [SCENE [SPP [ROUNDS [SAMPLING]]]]
#   defaults: configs/scenes/vases.yaml, 16 spp, 5 rounds, mis; 2 threads, 40x40x80 tables
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
a=$1 b=$2
scene=${3:-$root/configs/scenes/vases.yaml}
spp=${4:-16} rounds=${5:-5} sampling=${6:-mis}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

rate() {  # rate BINARY TAG: one render's samples per second (each binary its own results root)
  mkdir -p "$work/$2"
  "$1" --results "$work/$2" render "$scene" --spp "$spp" --sampling "$sampling" --table 40x40x80 --threads 2 \
    --json --out "$work/$2/image.exr" | sed -n 's/.*"samples_per_s":\([0-9.e+]*\).*/\1/p'
}
rate "$a" a >/dev/null  # warm the table caches of both
rate "$b" b >/dev/null
ra=() rb=() ratios=()
for ((i = 0; i < rounds; i++)); do
  if ((i % 2 == 0)); then x=$(rate "$a" a); y=$(rate "$b" b); else y=$(rate "$b" b); x=$(rate "$a" a); fi
  ra+=("$x") rb+=("$y") ratios+=("$(awk -v x="$x" -v y="$y" 'BEGIN { printf "%.4f", y / x }')")
done
median() { printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
echo "scene $(basename "$scene"), $spp spp, $sampling, $rounds rounds"
echo "A samples/s: median $(median "${ra[@]}")  (${ra[*]})"
echo "B samples/s: median $(median "${rb[@]}")  (${rb[*]})"
# A distribution-free interval for the median ratio: the order statistics of
# ranks r and n + 1 - r hold the median with probability 1 - 2 P(X < r), X
# binomial (n, 1/2), whatever the noise's distribution; r is the largest rank
# (at least 1) that keeps that at 95% or more (below 6 rounds none does:
# the printed coverage says what it is).
interval() {
  printf '%s\n' "$@" | sort -g | awk '{ v[NR] = $1 } END {
    n = NR; r = 1; p = 0.5 ^ n; below = p  # below: P(X < r); p: P(X = r - 1)
    while (r + 1 <= (n + 1) / 2) {
      p *= (n - r + 1) / r
      if (2 * (below + p) > 0.05) break
      below += p; r++
    }
    printf "%s to %s (ranks %d and %d of %d, %.1f%%)", v[r], v[n + 1 - r], r, n + 1 - r, n, 100 * (1 - 2 * below) }'
}
echo "ratio B / A: median $(median "${ratios[@]}")  (${ratios[*]})"
echo "ratio B / A: interval for the median $(interval "${ratios[@]}")"
