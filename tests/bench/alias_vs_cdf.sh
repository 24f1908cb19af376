#!/usr/bin/env bash
# The alias sampler against a binary search over a CDF of the same PMF, as
# the paired ratio of many short runs: ns per sampled direction for each, and
# their ratio, taken side by side within each run so that the host's clock
# (which moves from second to second on these VMs) cancels out of it.
#
#   tests/bench/alias_vs_cdf.sh [ROUNDS]    # default 21 (about half a minute)
#
# Each round is one process of nefbm_table_bench running the three
# SampleGivenUniforms benchmarks (alias, CDF, and the uniform-cell floor both
# share) and BM_ClockCycle with interleaved repetitions; a round's figure for
# each is the median of its repetitions, and its ratio is CDF / alias.
# Printed: the median over the rounds of each, the ratio's median and range,
# and the targets of the tables issue (at most 20 ns a sampled direction, at
# least 4 times faster than the CDF). The clock is printed too: these hosts
# have a slow state, in which the add chain runs at half speed and the alias
# sampler slows more than the CDF's search (tests/bench/README.md, "The alias
# sampler against a CDF search"). Uses bash and python3 (standard library)
# only; builds the benchmark first if it is missing.
set -euo pipefail

ROUNDS=${1:-21}
[[ $ROUNDS =~ ^[1-9][0-9]*$ ]] || { echo "usage: $0 [ROUNDS] (a positive integer)" >&2; exit 2; }
command -v python3 > /dev/null || { echo "alias_vs_cdf.sh: needs python3 (apt-get install python3)" >&2; exit 1; }
cd "$(dirname "$0")/../.."
BENCH=build/release/tests/nefbm_table_bench
[[ -x $BENCH ]] || { ./nefbm --help > /dev/null; }
[[ -x $BENCH ]] || { echo "alias_vs_cdf.sh: $BENCH was not built" >&2; exit 1; }

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for ((i = 0; i < ROUNDS; ++i)); do
  "$BENCH" --benchmark_filter='BM_SampleGivenUniforms|BM_ClockCycle' --benchmark_repetitions=5 \
    --benchmark_enable_random_interleaving=true --benchmark_min_time=0.05 \
    --benchmark_report_aggregates_only=true --benchmark_format=json > "$TMP/round$i.json" 2> /dev/null
done

python3 - "$TMP" "$ROUNDS" <<'PY'
import json, statistics, sys
tmp, rounds = sys.argv[1], int(sys.argv[2])
names = {"alias": "BM_SampleGivenUniformsAlias", "cdf": "BM_SampleGivenUniformsCdf", "floor": "BM_SampleGivenUniformsUniformCell"}
runs = []
for i in range(rounds):
    bench = json.load(open(f"{tmp}/round{i}.json"))["benchmarks"]
    med = {b["run_name"]: b["cpu_time"] for b in bench if b.get("aggregate_name") == "median"}
    runs.append({k: med[v] for k, v in names.items()})
    runs[-1]["ghz"] = 1000.0 / med["BM_ClockCycle"]  # 1000 dependent adds
for r in runs:
    r["ratio"] = r["cdf"] / r["alias"]
m = {k: statistics.median(r[k] for r in runs) for k in ("alias", "cdf", "floor", "ratio", "ghz")}
ratios = sorted(r["ratio"] for r in runs)
print(f"rounds: {rounds} (each the median of 5 interleaved repetitions); clock, from 1000 dependent adds: "
      f"median {m['ghz']:.2f} GHz, range {min(r['ghz'] for r in runs):.2f} to {max(r['ghz'] for r in runs):.2f}")
print(f"ns per sampled direction, medians: alias {m['alias']:.1f}  cdf {m['cdf']:.1f}  uniform-cell floor {m['floor']:.1f}")
print(f"ratio: {m['ratio']:.2f}  (cdf / alias, median of the rounds' ratios; range {ratios[0]:.2f} to {ratios[-1]:.2f})")
print(f"rounds at or under 20 ns: {sum(r['alias'] <= 20 for r in runs)} of {rounds}; at or over 4x: {sum(r['ratio'] >= 4 for r in runs)} of {rounds}")
print(f"target 20 ns: {'met' if m['alias'] <= 20 else 'missed'}; target 4x: {'met' if m['ratio'] >= 4 else 'missed'}")
PY
