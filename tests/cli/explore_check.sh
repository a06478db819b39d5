#!/usr/bin/env bash
# explore_check.sh PTVK STEM SCENE [SCENE ARGS...] -- [EXPLORER ARGS...]
#
# Runs `PTVK explore SCENE SCENE_ARGS EXPLORER_ARGS --screenshot STEM
# --validate` (scripted: EXPLORER_ARGS hold --frames N), then checks:
#  1. the per-frame lines: with the adaptive policy every moving frame used
#     the bucket sort and every still frame the exact sort; with --orbit at
#     least one frame moved with the bucket sort, and (adaptive) the frame
#     right after the last moving one used the exact sort;
#  2. `PTVK render SCENE SCENE_ARGS` with the camera the explorer printed and
#     the size, colouring, opacity scale and sorter of its last frame gives
#     the explorer's screenshot within the golden tolerance (linear max abs
#     0.004, as in tests/golden/*.tolerance);
#  3. the window the explorer presented (read back from the swapchain,
#     STEM.window.exr) is that render composited and sRGB encoded: at most
#     half an 8-bit step (0.5/255, plus float rounding) from it in sRGB over
#     the background $EXPLORE_BG (default 1,1,1), and no pixel off by more
#     than 1/255.
set -u
ptvk=$1; stem=$2; scene=$3; shift 3
scene_args=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do scene_args+=("$1"); shift; done
[ $# -gt 0 ] && shift
explore_args=("$@")
bg=${EXPLORE_BG:-1,1,1}
fail() { echo "FAIL: $*"; exit 1; }

mkdir -p "$(dirname "$stem")"
rm -f "$stem.exr" "$stem.png" "$stem.window.exr" "$stem.render.exr"
log=$("$ptvk" explore "$scene" "${scene_args[@]}" "${explore_args[@]}" --screenshot "$stem" --validate 2>&1)
rc=$?
echo "$log"
[ $rc -eq 0 ] || fail "ptvk explore exited with $rc"

frames=$(echo "$log" | grep -E '^frame [0-9]+ ')
[ -n "$frames" ] || fail "no per-frame lines"
adaptive_bad=$(echo "$frames" | grep 'policy=adaptive' |
    grep -E 'moving=1 sorter=exact|moving=0 sorter=bucket' || true)
[ -z "$adaptive_bad" ] || fail "adaptive policy broken (bucket while moving, exact when still): $adaptive_bad"
case " ${explore_args[*]} " in
*" --orbit "*)
    echo "$frames" | grep -q 'moving=1 sorter=bucket' || fail "no moving frame with the bucket sort"
    last_moving=$(echo "$frames" | grep -n 'moving=1' | tail -1 | cut -d: -f1)
    after=$(echo "$frames" | sed -n "$((last_moving + 1))p")
    [ -n "$after" ] || fail "no still frame after the motion"
    # A sorter switched away from adaptive (key s) sorts the same either way.
    if echo "$after" | grep -q 'policy=adaptive'; then
        echo "$after" | grep -q 'moving=0 sorter=exact' ||
            fail "the frame after the motion stopped did not use the exact sort: $after"
    fi
    ;;
esac
last=$(echo "$frames" | tail -1)
field() { echo "$last" | tr ' ' '\n' | sed -n "s/^$1=//p"; }
size=$(field size); colouring=$(field colouring); opacity=$(field opacity); sorter=$(field sorter); tf=$(field tf)
[ "$tf" = scene ] || fail "the last frame uses TF preset '$tf', which ptvk render cannot reproduce"
camera=$(echo "$log" | sed -n 's/^"camera": //p' | tail -1)
[ -n "$camera" ] || fail "the explorer printed no camera"
[ -s "$stem.exr" ] && [ -s "$stem.png" ] || fail "no screenshot $stem.exr / $stem.png"
[ -s "$stem.window.exr" ] || fail "no window read-back $stem.window.exr"

"$ptvk" render "$scene" "${scene_args[@]}" --set "camera=$camera" --set "image.width=${size%x*}" \
    --set "image.height=${size#*x}" --set "render.colouring=$colouring" \
    --set "transfer_function.opacity_scale=$opacity" --set "render.sort=$sorter" \
    -o "$stem.render.exr" -q --validate || fail "ptvk render failed"

# max_of SPACE DIFF_OUTPUT -> the "max" figure of that row.
max_of() { echo "$2" | grep "^$1" | sed -E 's/.* max ([^ ]+) .*/\1/'; }
above_of() { echo "$2" | grep "^$1" | sed -E 's/.*>1\/255 ([^%]+)%.*/\1/'; }
d=$("$ptvk" diff "$stem.exr" "$stem.render.exr" --background "$bg") || fail "ptvk diff failed"
echo "explorer screenshot vs ptvk render:"; echo "$d"
awk -v m="$(max_of linear "$d")" 'BEGIN { exit !(m <= 0.004) }' || fail "screenshot differs from ptvk render"
d=$("$ptvk" diff "$stem.window.exr" "$stem.render.exr" --background "$bg") || fail "ptvk diff failed"
echo "presented window vs ptvk render:"; echo "$d"
awk -v m="$(max_of sRGB "$d")" -v f="$(above_of sRGB "$d")" 'BEGIN { exit !(m <= 0.5 / 255 + 1e-5 && f == 0) }' ||
    fail "the presented window differs from ptvk render by more than the 8-bit rounding"
echo "OK"
