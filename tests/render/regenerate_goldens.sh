#!/bin/sh
# Rewrites tests/render/golden/*.png from the current renderer. Usage: tests/render/regenerate_goldens.sh BUILD_DIR
set -eu
build=${1:?usage: $0 BUILD_DIR}
QL_REGENERATE_GOLDENS=1 "$build/test_render" --gtest_filter='AllStages/*'
echo "goldens rewritten; review them before committing: git status tests/render/golden"
