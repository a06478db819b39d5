#!/usr/bin/env bash
# explore_window_capture.sh PTVK OUTDIR SCENE [SCENE ARGS...]
#
# Under X (run it inside with_xvfb.sh): opens the interactive explorer on
# SCENE, grabs what the X server shows in its window and checks it is
# exactly (every pixel, every 8-bit channel) the PNG `PTVK render` writes for
# the same scene. This checks the presentation path end to end, including
# the swapchain format's byte order, which the swapchain read-back in
# explore_check.sh cannot see. The explorer's first frame is a still one
# (exact sort), like `ptvk render` of a scene with the exact sorter.
# Without a window manager the window sits at the root's origin with no
# border. Needs ImageMagick's `import`, `compare` and `identify`; exits 77 (skipped)
# without them.
set -u
ptvk=$1; out=$2; scene=$3; shift 3
command -v import >/dev/null && command -v compare >/dev/null && command -v identify >/dev/null ||
    { echo "ImageMagick (import, compare, identify) is not installed: skipped"; exit 77; }
mkdir -p "$out"
fail() { echo "FAIL: $*"; [ -f "$out/explore.log" ] && cat "$out/explore.log"; exit 1; }

"$ptvk" render "$scene" "$@" --set render.sort=exact -o "$out/render.png" -q || fail "ptvk render failed"
size=$(identify -format '%wx%h' "$out/render.png") || fail "cannot read $out/render.png"

"$ptvk" explore "$scene" "$@" --set render.sort=exact --verbose --validate >"$out/explore.log" 2>&1 &
pid=$!
trap 'kill "$pid" 2>/dev/null; wait "$pid" 2>/dev/null' EXIT
# Wait for the first frame, then for the X server to show it (the present is
# asynchronous): retry the grab for a few seconds.
for _ in $(seq 1 600); do
    grep -q '^frame 0 ' "$out/explore.log" && break
    kill -0 "$pid" 2>/dev/null || fail "the explorer exited before its first frame"
    sleep 0.1
done
grep -q '^frame 0 ' "$out/explore.log" || fail "no first frame within 60 s"
diff_px=unknown
for _ in $(seq 1 20); do
    import -window root -crop "$size+0+0" +repage "$out/window.png" 2>/dev/null
    diff_px=$(compare -metric AE "$out/window.png" "$out/render.png" "$out/window_diff.png" 2>&1)
    [ "$diff_px" = 0 ] && break
    sleep 0.25
done
kill -0 "$pid" 2>/dev/null || fail "the explorer died"
[ "$diff_px" = 0 ] || fail "the window differs from ptvk render in $diff_px pixels (see $out/window_diff.png)"
echo "OK: the window ($size) shows exactly the PNG of ptvk render"
