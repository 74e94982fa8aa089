#!/usr/bin/env bash
# Installs what is missing, builds Release into build/, then runs quadlayout.
# With no arguments: opens the viewer on the built-in default mesh (or, without a display, solves it and
# writes a rendered PNG of its layout). With arguments: runs `quadlayout ARGS...`.
set -euo pipefail
source "$(dirname "$0")/scripts/common.sh"
cd "$QL_ROOT"
ql_ensure_packages
ql_build build Release
bin="$QL_ROOT/build/quadlayout"
if [ $# -gt 0 ]; then
  ql_say "running: quadlayout $*"
  exec "$bin" "$@"
fi
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && "$bin" check-display >/dev/null 2>&1; then
  ql_say "opening the viewer on the default mesh"
  exec "$bin"
fi
ql_say "no display: solving the default mesh and writing its layout to build/default_layout.png"
"$bin" solve default --out build/default_run
"$bin" render default --stage layout --out build/default_layout.png --width 1600 --height 1200 \
  || ql_say "rendering failed (see above); the solve report is in build/default_run/report.json"
ql_say "wrote build/default_layout.png and build/default_run/"
