#!/usr/bin/env bash
# Paired rounds of `ptvk render`: each round renders SCENE once with every
# variant, one after the other, so that the machine's drift (lavapipe on
# this project's VM moves by 10-15% over minutes) falls on all of them
# alike. Prints, per variant, the range and median over the rounds of the
# mean frame (first frame excluded: shader compilation), its draw and
# classify stages and the CPU's sort + upload, and the median and range of
# the per-round difference of the frame against the first variant. Figures
# are printed, never asserted.
#
#   scripts/ab_rounds.sh SCENE FRAMES ROUNDS LABEL=BINARY[@SET,SET...] ...
#   e.g. scripts/ab_rounds.sh scenes/bench/w1_grid48.json 8 5 \
#          old=/tmp/old/ptvk new=./build/ptvk new_avg=./build/ptvk@render.colouring=average
#   DATA=DIR   a data root for meshes outside build/bench_meshes (default ../shared/data)
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 4 ] || { sed -n 2,14p "$0"; exit 2; }
scene=$1 frames=$2 rounds=$3
shift 3
DATA=${DATA:-../shared/data}
. scripts/bench_meshes.sh
OUT=$(mktemp -d)
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$OUT}
for r in $(seq "$rounds"); do
  for spec in "$@"; do
    label=${spec%%=*} rest=${spec#*=}
    bin=${rest%%@*} sets=""
    [ "$bin" != "$rest" ] && sets=${rest#*@}
    args=()
    IFS=, read -ra list <<<"$sets"
    for s in "${list[@]}"; do [ -n "$s" ] && args+=(--set "$s"); done
    "$bin" render "$scene" --data "$MESHES" --data "$DATA" --frames "$frames" -q -o "$OUT/$label.png" "${args[@]}"
    cp "$OUT/$label.report.json" "$OUT/round$r.$label.json"
  done
done
/usr/bin/python3 - "$OUT" "$rounds" "$@" <<'PY'
import json, statistics as st, sys
out, rounds, specs = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
labels = [s.split("=", 1)[0] for s in specs]
def stage(label, r, key):
    frames = json.load(open(f"{out}/round{r}.{label}.json"))["frames"]
    frames = frames[1:] or frames
    return st.mean(f["ms"][key] for f in frames)
for label in labels:
    total = [stage(label, r, "total") for r in range(1, rounds + 1)]
    draw = [stage(label, r, "draw_submit") for r in range(1, rounds + 1)]
    classify = [stage(label, r, "classify_submit") for r in range(1, rounds + 1)]
    cpu = [stage(label, r, "sort") + stage(label, r, "upload") for r in range(1, rounds + 1)]
    diff = [t - stage(labels[0], r, "total") for r, t in enumerate(total, 1)]
    print(f"{label}: frame {min(total):.0f}-{max(total):.0f} ms (median {st.median(total):.0f}), "
          f"draw median {st.median(draw):.0f}, classify median {st.median(classify):.1f}, "
          f"sort + upload median {st.median(cpu):.1f}; "
          f"against {labels[0]}: median {st.median(diff):+.0f} ms [{min(diff):+.0f}, {max(diff):+.0f}]")
PY
