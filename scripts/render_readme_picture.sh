#!/usr/bin/env bash
# Renders the pictures at the top of README.md into assets/: the built-in default mesh (a cube whose side belt is
# reglued with a twist) with its base complex (the initial separatrices) and with its optimal layout.
#
# usage: scripts/render_readme_picture.sh [BUILD_DIR]   (default build/; it must hold quadlayout)
set -euo pipefail
source "$(dirname "$0")/common.sh"
build="${1:-$QL_ROOT/build}"
ql="$build/quadlayout"
[ -x "$ql" ] || { echo "render_readme_picture.sh: $ql is missing (build it first: ./run.sh)" >&2; exit 2; }
mkdir -p "$QL_ROOT/assets"
for stage in initial layout; do
  "$ql" render default --stage "$stage" --out "$QL_ROOT/assets/default_$stage.png" \
    --width 360 --height 270 --up z --flat
done
