#!/usr/bin/env bash
# nefbm against Intel Embree's own path tracer tutorial on the Cornell box.
#
#   tests/bench/render_vs_embree.sh [SPP [MAX_PATH_LENGTH [REPETITIONS]]]   (defaults 16 4 5)
#
# The scene is Embree's models/cornell_box.ecs (its OBJ, its point light, its camera),
# rebuilt for nefbm as configs/scenes/cornell.yaml. Both render 512 x 512 on 2 threads,
# with the same spp and path length (Embree's --max-path-length, nefbm's --max-depth:
# 1 = camera ray + direct light). The programs run alternately, REPETITIONS times each,
# and the table gives medians.
#
# Equal work is one image of 512 x 512 x SPP samples:
# - nefbm: one `nefbm render ... --json`; its own samples/s and rays/s (render_seconds:
#   the render loop only, after scene assembly and the BVH build), both `--sampling light`
#   (next-event estimation + cosine continuation: the strategy for a point light) and mis.
# - Embree: one process `pathtracer ... --benchmark 1 1`, i.e. one frame rendered and
#   discarded (frame 0: it converts the scene and builds the BVH inside that first
#   render call, and starts the threads), then one timed frame of SPP samples per pixel.
#   Embree prints fps (BENCHMARK_RENDER_AVG) and Mrays/s (BENCHMARK_RENDER_MRAYPS_AVG);
#   with a single timed frame its outlier filter (which drops the slowest quarter of
#   frames) drops nothing, so these are that frame's own figures. Its rays are counted by
#   the tutorial itself: one per rtcIntersect1 and one per rtcOccluded1. The skipped
#   frame's fps is printed too ("cold"), the fairer match for nefbm's single cold pass.
#
# Uses bash, coreutils and python3 (standard library) only; installs embree-tools if
# `pathtracer` is missing and builds nefbm through ./nefbm (incremental).
set -euo pipefail

ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
SPP=${1:-16}
DEPTH=${2:-4}
REPS=${3:-5}
WIDTH=512
HEIGHT=512
THREADS=2
ECS=/usr/share/doc/embree3/models/cornell_box.ecs
SCENE=$ROOT/configs/scenes/cornell.yaml
NEFBM=$ROOT/build/release/bin/nefbm

for v in "$SPP" "$DEPTH" "$REPS"; do
  [[ $v =~ ^[1-9][0-9]*$ ]] || { echo "usage: $0 [SPP [MAX_PATH_LENGTH [REPETITIONS]]] (positive integers)" >&2; exit 2; }
done

if ! command -v pathtracer >/dev/null 2>&1 || [ ! -f "$ECS" ]; then
  echo "render_vs_embree: installing embree-tools" >&2
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get update -qq >&2 && $sudo apt-get install -y -qq --no-install-recommends embree-tools >/dev/null ||
    { echo "render_vs_embree: could not install embree-tools" >&2; exit 1; }
fi
"$ROOT/nefbm" --help >/dev/null  # builds (incrementally) when sources changed

TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

EMBREE_CMD=(pathtracer -c "$ECS" --size "$WIDTH" "$HEIGHT" --threads "$THREADS" --spp "$SPP"
            --max-path-length "$DEPTH" --benchmark 1 1)
nefbm_cmd() {  # nefbm_cmd SAMPLING: the nefbm command line for one strategy
  NEFBM_CMD=("$NEFBM" --results "$TMP" render "$SCENE" --spp "$SPP" --max-depth "$DEPTH" --threads "$THREADS"
             --sampling "$1" --json --out "$TMP/nefbm_$1.exr")
}

now() { date +%s.%N; }

# run_timed OUTFILE CMD...: runs CMD with stdout+stderr to OUTFILE, appends the process's
# wall seconds to OUTFILE.wall; on failure shows the output and stops.
run_timed() {
  local out=$1; shift
  local t0 t1
  t0=$(now)
  if ! "$@" >"$out" 2>&1; then
    echo "render_vs_embree: failed: $*" >&2
    cat "$out" >&2
    exit 1
  fi
  t1=$(now)
  echo "$t0 $t1" >>"$out.wall"
}

run_embree() { run_timed "$TMP/embree.$1" "${EMBREE_CMD[@]}"; cat "$TMP/embree.$1" >>"$TMP/embree.all"; echo "@@END" >>"$TMP/embree.all"; cat "$TMP/embree.$1.wall" >>"$TMP/embree.walls"; }
run_nefbm() {  # run_nefbm SAMPLING REP
  nefbm_cmd "$1"
  run_timed "$TMP/nefbm_$1.$2" "${NEFBM_CMD[@]}"
  tail -n 1 "$TMP/nefbm_$1.$2" >>"$TMP/nefbm_$1.jsonl"
  cat "$TMP/nefbm_$1.$2.wall" >>"$TMP/nefbm_$1.walls"
}

echo "Cornell box, ${WIDTH}x${HEIGHT}, $THREADS threads, spp $SPP, max path length $DEPTH, $REPS repetitions"
nefbm_cmd light
echo "nefbm:  ${NEFBM_CMD[*]}   (and --sampling mis)"
echo "Embree: ${EMBREE_CMD[*]}"
: >"$TMP/embree.all"
for ((r = 1; r <= REPS; r++)); do
  if ((r % 2)); then  # alternate which program goes first
    run_nefbm light "$r"; run_nefbm mis "$r"; run_embree "$r"
  else
    run_embree "$r"; run_nefbm light "$r"; run_nefbm mis "$r"
  fi
done

python3 - "$TMP" "$WIDTH" "$HEIGHT" "$SPP" <<'PY'
import json, re, statistics, sys

tmp, w, h, spp = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
samples = w * h * spp  # per image / per Embree frame


def walls(path):
    return [float(b) - float(a) for a, b in (line.split() for line in open(path))]


def med(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def spread(xs):  # (max - min) / median
    m = med(xs)
    return (max(xs) - min(xs)) / m if xs and m else None


rows = {}  # name -> dict of lists
for s in ("light", "mis"):
    js = [json.loads(l) for l in open(f"{tmp}/nefbm_{s}.jsonl")]
    for j in js:
        if j["samples"] != samples:
            sys.exit(f"nefbm rendered {j['samples']} samples, expected {samples}")
    rows[f"nefbm {s}"] = dict(
        sps=[j["samples_per_s"] for j in js],
        rps=[j["rays_per_s"] for j in js],
        rs=[j["render_seconds"] for j in js],
        ws=walls(f"{tmp}/nefbm_{s}.walls"),
        rays_per_sample=[(j["camera_rays"] + j["extension_rays"] + j["shadow_rays"]) / j["samples"] for j in js],
        camera=[j["camera_rays"] / j["samples"] for j in js],
        extension=[j["extension_rays"] / j["samples"] for j in js],
        shadow=[j["shadow_rays"] / j["samples"] for j in js],
    )

warm, cold = dict(sps=[], rps=[], rs=[], ws=[], rays_per_sample=[]), dict(sps=[], rps=[], rs=[], ws=[], rays_per_sample=[])
rays_known = True
for block in open(f"{tmp}/embree.all").read().split("@@END")[:-1]:
    fps = re.search(r"^BENCHMARK_RENDER_AVG ([0-9.eE+-]+)", block, re.M)
    mrays = re.search(r"^BENCHMARK_RENDER_MRAYPS_AVG ([0-9.eE+-]+)", block, re.M)
    fps0 = re.search(r"^frame \[\s*0 /\s*\d+\]:\s*([0-9.eE+-]+) fps \(skipped\)", block, re.M)
    if not fps or not fps0:
        sys.exit("could not read Embree's benchmark output:\n" + block)
    fps, fps0 = float(fps.group(1)), float(fps0.group(1))
    warm["sps"].append(samples * fps)
    warm["rs"].append(1.0 / fps)
    cold["sps"].append(samples * fps0)
    cold["rs"].append(1.0 / fps0)
    if mrays:
        rays_frame = float(mrays.group(1)) * 1e6 / fps  # Mrays/s x frame seconds
        warm["rps"].append(float(mrays.group(1)) * 1e6)
        warm["rays_per_sample"].append(rays_frame / samples)
        cold["rps"].append(rays_frame * fps0)  # frame 0's count is not printed: same count assumed
    else:
        rays_known = False
warm["ws"] = walls(f"{tmp}/embree.walls")
cold["ws"] = [None] * len(warm["ws"])
if not rays_known:
    warm["rps"] = cold["rps"] = warm["rays_per_sample"] = []
rows["Embree warm"] = warm
rows["Embree cold"] = cold


def fmt(x, f):
    return "n/a" if x is None else f.format(x)


print()
print(f"{'program':<13} {'samples/s':>11} {'rays/s':>11} {'rays/sample':>11} {'render s':>9} {'process s':>9} {'spread':>7}")
for name, r in rows.items():
    rps = fmt(med(r["rps"]), "{:.4g}") + ("~" if name == "Embree cold" and r["rps"] else "")
    print(f"{name:<13} {fmt(med(r['sps']), '{:.4g}'):>11} {rps:>11} "
          f"{fmt(med(r['rays_per_sample']), '{:.3f}'):>11} {fmt(med(r['rs']), '{:.3f}'):>9} "
          f"{fmt(med(r['ws']), '{:.2f}'):>9} {fmt(spread(r['sps']), '{:.1%}'):>7}")
print("  render s: one image of %d x %d x %d samples (Embree: one frame). process s: whole process wall time"
      % (w, h, spp))
print("  (Embree's includes loading, its discarded warm-up frame 0 and exit). spread: (max - min) / median of samples/s.")
print("  Embree cold = frame 0 (scene conversion + BVH build + thread start inside it);"
      " ~ = its rays/s assumes frame 1's ray count.")
for s in ("light", "mis"):
    r = rows[f"nefbm {s}"]
    print(f"  nefbm {s} rays per sample: {med(r['rays_per_sample']):.3f} = camera {med(r['camera']):.3f}"
          f" + extension {med(r['extension']):.3f} + shadow {med(r['shadow']):.3f}")
if rays_known:
    print(f"  Embree rays per sample: {med(warm['rays_per_sample']):.3f} (rtcIntersect1 + rtcOccluded1 calls,"
          " its own count: Mrays/s x frame seconds)")
else:
    print("  Embree's build printed no Mrays/s (RAY_STATS off): its ray count is unknown, so only samples/s and"
          " time for equal work are compared.")

print()
ratios = []
for s in ("light", "mis"):
    for ref in ("warm", "cold"):
        n, e = rows[f"nefbm {s}"], rows[f"Embree {ref}"]
        print(f"ratio: {med(n['sps']) / med(e['sps']):.2f}   samples/s  nefbm {s} / Embree {ref}")
        if rays_known:
            print(f"ratio: {med(n['rps']) / med(e['rps']):.2f}   rays/s     nefbm {s} / Embree {ref}"
                  + ("  (Embree cold rays estimated)" if ref == "cold" else ""))
if rays_known:
    x = med(rows["nefbm light"]["rps"]) / med(warm["rps"])
    print(f"target: rays/s nefbm light / Embree warm >= 1.00: {'met' if x >= 1.0 else 'NOT met'} ({x:.2f})")
print("Notes: the ray counts are each program's own and are not the same work: rays/s compares tracing"
      " throughput,\nsamples/s compares cost per image. Embree's tutorial shades in float with its own RNG, traces a"
      " shadow ray\nat every hit (even with the light behind the surface), has no Russian roulette (a path stops only"
      " at the\nlength limit, a miss, or throughput < 0.01) and renders progressive frames (frame k accumulates onto"
      " the\nprevious ones; each frame is SPP new samples per pixel, equal work to one nefbm render).")
PY
