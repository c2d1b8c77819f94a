#!/usr/bin/env bash
# pvpython with a private X server: Debian's pvpython needs one even to render off screen, and
# its --force-offscreen-rendering crashes. `xvfb-run -a` is not enough on its own: now and then
# the first render finds no server yet ("vtkXOpenGLRenderWindow: bad X server connection"), so
# this starts Xvfb itself and waits for it with -displayfd, which Xvfb answers only once it
# accepts connections.
#   scripts/pvpython-headless.sh scripts/pv_check_xdmf.py DIR/final.xdmf --png OUT.png
set -euo pipefail
command -v Xvfb >/dev/null || { echo "pvpython-headless: Xvfb missing (package xvfb)" >&2; exit 2; }
command -v pvpython >/dev/null || { echo "pvpython-headless: pvpython missing (package python3-paraview)" >&2; exit 2; }
fifo=$(mktemp -u)
mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$fifo" 2>/dev/null &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null; wait "$xvfb" 2>/dev/null; rm -f "$fifo"' EXIT
read -r -t 30 display <"$fifo" || { echo "pvpython-headless: Xvfb did not start" >&2; exit 1; }
DISPLAY=":$display" pvpython "$@"
