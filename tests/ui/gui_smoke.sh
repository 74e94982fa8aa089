#!/bin/sh
# GUI test: starts the real quadlayout window on a virtual display, steps through every stage, takes a screenshot
# through the GUI path, then drives the viewer with synthetic mouse and keys (--gui-script: the Open and Error
# dialogs, recent files, ties on gen:zigzag, an infeasible fixing, picking, the Screenshot window, the picked port)
# and checks it exits 0 with every check passed. Usage: gui_smoke.sh QUADLAYOUT_BINARY OUT_DIR
# Exit 77 (ctest: skipped) when neither Xvfb nor a DISPLAY is available.
set -u
bin=${1:?usage: gui_smoke.sh QUADLAYOUT_BINARY OUT_DIR}
out=${2:?usage: gui_smoke.sh QUADLAYOUT_BINARY OUT_DIR}
mkdir -p "$out"
out=$(cd "$out" && pwd) # absolute: the viewer runs in it, and its script changes the working folder
rm -f "$out/smoke.png" "$out/window.png" "$out"/gui_*.png
rm -rf "$out/config"
# A small mesh file for the Open dialog and the recent files: an L of three unit squares.
printf 'v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nv 1 1 0\nv 2 1 0\nv 0 2 0\nv 1 2 0\nf 1 2 5 4\nf 2 3 6 5\nf 4 5 8 7\n' >"$out/tiny.obj"
export XDG_CONFIG_HOME="$out/config" # never touch the user's settings
# In sanitizer builds: libglvnd unloads the GL driver before LeakSanitizer runs, so the driver's own leaks show up
# as "<unknown module>" and cannot be suppressed by name. Leak checking is therefore off for this one process
# (memory errors are still caught); the project's leaks are checked by the render and ui tests. Harmless otherwise.
export LSAN_OPTIONS="${LSAN_OPTIONS:+$LSAN_OPTIONS:}detect_leaks=0"
run_viewer() {
  (cd "$out" && timeout -k 10 180 "$bin" view default --smoke-test "$out/smoke.png" --capture-window "$out/window.png" \
    --gui-script . --timeout 120)
}

status=0
if command -v Xvfb >/dev/null 2>&1; then
  # A private Xvfb on a free display: -displayfd prints the display number it picked.
  fifo="$out/displayfd"
  rm -f "$fifo"
  Xvfb -displayfd 1 -screen 0 1280x800x24 -nolisten tcp >"$fifo" 2>"$out/xvfb.log" &
  xvfb=$!
  n=0
  while [ ! -s "$fifo" ] && [ $n -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
  if [ ! -s "$fifo" ]; then
    echo "gui_smoke: Xvfb did not start (see $out/xvfb.log)"
    kill "$xvfb" 2>/dev/null
    exit 1
  fi
  DISPLAY=":$(head -n 1 "$fifo")"
  export DISPLAY
  run_viewer
  status=$?
  kill "$xvfb" 2>/dev/null
  wait "$xvfb" 2>/dev/null
elif [ -n "${DISPLAY:-}" ]; then
  run_viewer
  status=$?
else
  echo "gui_smoke: SKIPPED: neither Xvfb nor a DISPLAY is available"
  exit 77
fi

if [ $status -ne 0 ]; then
  echo "gui_smoke: the viewer exited with $status"
  exit 1
fi
for f in smoke.png window.png gui_ties.png gui_port.png; do
  if [ ! -s "$out/$f" ]; then
    echo "gui_smoke: $out/$f was not written"
    exit 1
  fi
done
echo "gui_smoke: passed ($out/smoke.png, $out/window.png)"
