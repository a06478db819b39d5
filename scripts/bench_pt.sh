#!/usr/bin/env bash
# Prints the fan-draw benchmark figures for a scene (default: the 48^3 grid
# at 512^2, rotating, bucket sort, average colouring): mean ms per frame and
# per stage, M tets/s end to end, the raster-only baseline ratio and device
# bytes per tet. Figures are printed, never asserted.
set -euo pipefail
cd "$(dirname "$0")/.."
SCENE=${1:-scenes/bench/grid48.json}
BIN=${PTVK_BIN:-./build/ptvk}  # the binary (alternate old and new builds to compare)
FRAMES=${FRAMES:-36}
OUT=$(mktemp -d)
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$OUT}
# PT timings and memory first; the baseline (whose capture buffer and
# interleaved redraws would disturb both) in a separate run.
"$BIN" render "$SCENE" --frames "$FRAMES" -o "$OUT/pt.png" -q
"$BIN" render "$SCENE" --frames "$(( FRAMES / 3 + 1 ))" --baseline -o "$OUT/base.png" -q
/usr/bin/python3 - "$OUT/pt.report.json" "$OUT/base.report.json" <<'PY'
import json, sys, statistics as st
j = json.load(open(sys.argv[1])); b = json.load(open(sys.argv[2]))
mem = j
frames = j["frames"][1:] or j["frames"]          # the first frame pays shader JIT
def mean(k): return st.mean(f["ms"][k] for f in frames)
tets = j["mesh"]["tets"]
total = mean("total"); draw = mean("draw_submit")
base = st.mean(f["ms"]["raster_baseline_draw_submit"] for f in (b["frames"][1:] or b["frames"]))
print(f"device: {j['device']['name']} / {j['device']['driver_info']}")
print(f"mesh: {j['mesh']['source']}, {tets} tets; {j['size'][0]}x{j['size'][1]}; {len(frames)} frames averaged")
print(f"ms/frame {total:.1f} = classify {mean('classify_submit'):.1f} + readback {mean('readback'):.1f} "
      f"+ sort {mean('sort'):.1f} + upload {mean('upload'):.1f} + draw {mean('draw_submit'):.1f}")
print(f"end to end: {tets / total / 1e3:.2f} M tets/s (min frame {tets / max(f['ms']['total'] for f in frames) / 1e3:.2f}, "
      f"max {tets / min(f['ms']['total'] for f in frames) / 1e3:.2f})")
print(f"raster-only baseline draw {base:.1f} ms; PT draw {draw:.1f} ms = {draw / base:.2f}x; "
      f"PT frame / baseline draw = {total / base:.2f}x")
m = mem["memory"]
print(f"device bytes per tet: {m['bytes_per_tet']:.1f} (all allocations: {m['by_purpose']})")
PY
