#!/usr/bin/env bash
# The PTINT comparison workloads (README, "Against the paper's own program"), on PTINT's terms (the paper's own program, same
# mesh, camera and method): W1 every tet visible (constant TF, partial
# pre-integration, exact centroid order), W2 a realistic TF whose low run is
# transparent, W3 the paper's Spx. Prints, per workload: mean ms per stage
# over a 12-frame orbit with the first frame excluded, M tets/s end to end,
# screen coverage (pixels that differ from the background) of orbit frames
# 1, 6 and 12 (the first two from untimed runs of their own), device bytes
# per tet and which draw ran, tets per class (transparent = left out), and
# the raster-only baseline ratio (the same triangles, trivial shaders).
# Figures are printed, never asserted.
#
#   scripts/bench_ptint_workloads.sh [W1 W2 W3 ...]     (default: all three)
#   PTVK_BIN=path/to/ptvk   the binary (default ./build/ptvk)
#   SET="render.draw=pull"  extra --set overrides for every run
#   BASELINE=0              skip the raster-only baseline runs
#   DATA=DIR                data root holding spx/ (default ../shared/data)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${PTVK_BIN:-./build/ptvk}
DATA=${DATA:-../shared/data}
OUT=$(mktemp -d)
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$OUT}
. scripts/bench_meshes.sh
SETS=()
for s in ${SET:-}; do SETS+=(--set "$s"); done
WORKLOADS=("$@")
[ ${#WORKLOADS[@]} -gt 0 ] || WORKLOADS=(W1 W2 W3)
echo "commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- engine shaders || echo '+changes'); binary $BIN"
for w in "${WORKLOADS[@]}"; do
  case $w in
    W1) scene=scenes/bench/w1_grid48.json ;;
    W2) scene=scenes/bench/w2_grid48.json ;;
    W3) scene=scenes/bench/w3_spx.json ;;
    *) echo "unknown workload $w (W1, W2, W3)"; exit 2 ;;
  esac
  "$BIN" render "$scene" --data "$MESHES" --data "$DATA" --frames 12 -q -o "$OUT/$w.png" "${SETS[@]}"
  for k in 1 6; do
    "$BIN" render "$scene" --data "$MESHES" --data "$DATA" --frames $k -q -o "$OUT/${w}_frame$k.png" "${SETS[@]}"
  done
  if [ "${BASELINE:-1}" != 0 ]; then
    "$BIN" render "$scene" --data "$MESHES" --data "$DATA" --frames 4 --baseline -q -o "$OUT/${w}_base.png" "${SETS[@]}"
  fi
  /usr/bin/python3 - "$w" "$OUT/$w.report.json" "$OUT/$w.png" "$OUT/${w}_base.report.json" "$scene" <<'PY'
import json, os, sys, statistics as st
import matplotlib.image as mpimg
import numpy as np
w, rep, png, base, scene = sys.argv[1:6]
j = json.load(open(rep))
frames = j["frames"][1:] or j["frames"]       # the first frame pays shader JIT
def mean(k): return st.mean(f["ms"][k] for f in frames)
tets = j["mesh"]["tets"]
total = mean("total")
# Coverage: pixels that differ from the scene's background, in orbit frames
# 1, 6 and 12 (the timed run's last image): the orbit turns the mesh, so a
# long mesh such as Spx covers much less of the screen at one end of it.
bg = np.array(json.load(open(scene))["image"]["background"], dtype=np.float32)
def coverage(path):
    img = mpimg.imread(path)[..., :3]
    return float((np.abs(img - bg).max(axis=2) > 0.5 / 255).mean())
covs = [coverage(png.replace(".png", f"_frame{k}.png")) for k in (1, 6)] + [coverage(png)]
last = j["frames"][-1]
cls = last["classes"]
print(f"{w}: {j['mesh']['source']} {tets} tets, {j['size'][0]}x{j['size'][1]}, {len(frames)} frames; "
      f"device {j['device']['name']}")
print(f"  ms/frame {total:.1f} = classify {mean('classify_submit'):.1f} + readback {mean('readback'):.1f} + "
      f"sort {mean('sort'):.1f} + upload {mean('upload'):.1f} + draw {mean('draw_submit'):.1f}"
      + (f"; the draw records' gather {mean('gather_gpu'):.1f} runs with the upload" if mean('gather_gpu') > 0 else "") + "   "
      f"({tets / total / 1e3:.2f} M tets/s; frames {min(f['ms']['total'] for f in frames):.0f}.."
      f"{max(f['ms']['total'] for f in frames):.0f} ms)")
print(f"  coverage {100 * covs[-1]:.1f}% (orbit frames 1/6/12: {'/'.join(f'{100 * c:.1f}' for c in covs)}%, "
      f"mean {100 * st.mean(covs):.1f}%); {last.get('draw_path', 'pull')} draw, {j['memory']['bytes_per_tet']:.1f} device B/tet; "
      f"visible {last['visible']}, transparent {cls.get('transparent', 0)}, discarded {cls['discarded']}, "
      f"class 1..4 {cls['class1']}/{cls['class2']}/{cls['class3']}/{cls['class4']}, near plane {cls['near_plane']}")
if os.path.exists(base):
    b = json.load(open(base))
    bf = b["frames"][1:] or b["frames"]
    bd = st.mean(f["ms"]["raster_baseline_draw_submit"] for f in bf)
    pd = st.mean(f["ms"]["draw_submit"] for f in bf)
    print(f"  raster-only baseline draw {bd:.1f} ms; PT draw {pd:.1f} ms = {pd / bd:.2f}x")
PY
done
