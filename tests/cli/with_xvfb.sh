#!/usr/bin/env bash
# with_xvfb.sh CMD...: runs CMD with DISPLAY set to a private Xvfb server.
# A free display is picked from :90..:120 (no lock file and no socket), the
# server is started without TCP, CMD starts only once the server accepts
# connections, and the server is killed when this script exits, however it
# exits. CMD's exit status is passed on; 77 means no server could be started.
set -u
command -v Xvfb >/dev/null || { echo "with_xvfb.sh: Xvfb is not installed (apt-get install xvfb)"; exit 77; }

xvfb_pid=
cleanup() {
    if [ -n "$xvfb_pid" ]; then
        kill "$xvfb_pid" 2>/dev/null
        wait "$xvfb_pid" 2>/dev/null
    fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

log=$(mktemp)
for n in $(seq 90 120); do
    [ -e "/tmp/.X$n-lock" ] || [ -e "/tmp/.X11-unix/X$n" ] && continue
    Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp >"$log" 2>&1 &
    xvfb_pid=$!
    # Ours and up when the lock file holds our pid and the socket exists;
    # gone when a parallel run took the display between our check and its
    # start (then try the next one). The pid check keeps us from using the
    # other run's server, which dies with that run.
    ours() { [ "$({ tr -d ' \n' <"/tmp/.X$n-lock"; } 2>/dev/null)" = "$xvfb_pid" ] && [ -S "/tmp/.X11-unix/X$n" ]; }
    for _ in $(seq 1 200); do
        ours && break
        kill -0 "$xvfb_pid" 2>/dev/null || break
        sleep 0.05
    done
    if ours && kill -0 "$xvfb_pid" 2>/dev/null; then
        export DISPLAY=":$n"
        break
    fi
    kill "$xvfb_pid" 2>/dev/null
    wait "$xvfb_pid" 2>/dev/null
    xvfb_pid=
done
if [ -z "$xvfb_pid" ]; then
    echo "with_xvfb.sh: could not start Xvfb on any display from :90 to :120"
    cat "$log"
    rm -f "$log"
    exit 77
fi
rm -f "$log"
"$@"
