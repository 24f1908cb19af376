#!/usr/bin/env bash
# tests/fuzz/run.sh [SECONDS] [HARNESS...]: builds the libFuzzer harnesses in
# build/fuzz (clang, ASan + UBSan + LSan), runs every harness once on each of
# its regression files (tests/fuzz/regressions/<harness>/), then fuzzes each
# harness for SECONDS seconds (default 20) on a working copy of its corpus in
# build/fuzz/corpus-work/<harness>/. Exits non-zero on any finding: a crash,
# sanitizer report, leak, escaped exception, timeout (-timeout=10 s an input)
# or out-of-memory (-rss_limit_mb=2048). HARNESS names (material, scene, job,
# table, alias, checked_file, tiles) restrict the run to those.
# tests/fuzz/README.md says what each covers and what to do with a finding.
set -u

NEFBM_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
duration=${1:-20}
shift $(( $# > 0 ? 1 : 0 ))
case $duration in '' | *[!0-9]*) echo "usage: tests/fuzz/run.sh [SECONDS] [HARNESS...]" >&2; exit 2 ;; esac

# harness and its -max_len (bytes an input).
declare -A max_len=(
  [material]=8192 [scene]=8192 [job]=4096
  [table]=4096 [alias]=2048 [checked_file]=4096 [tiles]=8192 [measurements]=4096
)
all=(material scene job table alias checked_file tiles measurements)
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=("${all[@]}")
for h in "${harnesses[@]}"; do
  [ -n "${max_len[$h]:-}" ] || { echo "fuzz: no harness '$h' (one of: ${all[*]})" >&2; exit 2; }
done

# shellcheck source=../../cmake/bootstrap.sh
source "$NEFBM_ROOT/cmake/bootstrap.sh"
nefbm_packages+=("${nefbm_fuzz_packages[@]}")
nefbm_ensure_packages || exit 1

build=$NEFBM_ROOT/build/fuzz
mkdir -p "$build"
log=$build/build.log
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$NEFBM_ROOT/tests/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++ >"$log" 2>&1 ||
    { cat "$log" >&2; exit 1; }
fi
cmake --build "$build" -j "$(nproc)" >"$log" 2>&1 ||
  { tail -n 60 "$log" >&2; echo "fuzz: build failed, full log in $log" >&2; exit 1; }

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The harnesses' scratch folders (each removed at its normal exit), under one
# folder removed at the end: in memory where there is /dev/shm (the file
# harnesses write a file an input, several times faster there than on disk).
if [ -d /dev/shm ] && [ -w /dev/shm ]; then
  TMPDIR=$(mktemp -d /dev/shm/nefbm-fuzz.XXXXXX)
else
  TMPDIR=$(mktemp -d "$build/tmp.XXXXXX")
fi
export TMPDIR
trap 'rm -rf "$TMPDIR"' EXIT
mkdir -p "$build/logs"

status=0
summary=()

# 1. Regressions: every file found so far, run once each.
for h in "${harnesses[@]}"; do
  dir=$NEFBM_ROOT/tests/fuzz/regressions/$h
  [ -d "$dir" ] || continue
  files=("$dir"/*)
  [ -e "${files[0]}" ] || continue
  if "$build/${h}_fuzz" -timeout=10 -rss_limit_mb=2048 "${files[@]}" >"$build/logs/$h-regressions.log" 2>&1; then
    summary+=("$(printf '%-13s regressions: %d files, ok' "$h" "${#files[@]}")")
  else
    why=$(grep -a -m1 -oE "ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|libFuzzer): [^ ]+( [^ ]+)?|runtime error: .*|nefbm-fuzz: .*" "$build/logs/$h-regressions.log" | head -c 120)
    file=$(grep -a "^Running: " "$build/logs/$h-regressions.log" | tail -n 1 | sed 's/^Running: //')
    summary+=("$(printf '%-13s regressions: FAILED on %s: %s (log: %s)' "$h" "${file:-?}" "${why:-?}" "build/fuzz/logs/$h-regressions.log")")
    status=1
  fi
done

# 2. Fuzzing: SECONDS each, on build/fuzz/corpus-work/<harness> (seeded from
# tests/fuzz/corpus/<harness>; new inputs accumulate there, not in the tree).
for h in "${harnesses[@]}"; do
  work=$build/corpus-work/$h
  artifacts=$build/artifacts/$h
  mkdir -p "$work" "$artifacts"
  cp -n "$NEFBM_ROOT/tests/fuzz/corpus/$h"/* "$work"/ 2>/dev/null
  hlog=$build/logs/$h.log
  echo "fuzz: $h for ${duration}s (log: build/fuzz/logs/$h.log)" >&2
  "$build/${h}_fuzz" "$work" -max_total_time="$duration" -max_len="${max_len[$h]}" -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts/" >"$hlog" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$hlog" | tail -n 1)
  if [ -z "$execs" ]; then  # a crash ends the run before the final stats
    execs=$(grep -aoE '^#[0-9]+' "$hlog" | tail -n 1 | tr -d '#')
  fi
  size=$(find "$work" -maxdepth 1 -type f | wc -l)
  if [ $rc -eq 0 ]; then
    result=ok
  else
    status=1
    artifact=$(grep -aoE "Test unit written to [^ ]+" "$hlog" | tail -n 1 | sed 's/Test unit written to //')
    kind=$(grep -a -m1 -oE "ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|libFuzzer): [^ ]+( [^ ]+)?|runtime error: .*|nefbm-fuzz: .*" "$hlog" | head -c 120)
    result="FINDING: ${kind:-exit $rc}; reproducer: ${artifact:-see log}"
  fi
  summary+=("$(printf '%-13s executions: %s, corpus: %s files, result: %s' "$h" "${execs:-?}" "$size" "$result")")
done

printf '%s\n' "${summary[@]}"
[ $status -eq 0 ] && echo "fuzz: no findings" || echo "fuzz: findings above; logs in build/fuzz/logs/" >&2
exit $status
