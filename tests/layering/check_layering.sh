#!/bin/sh
# Checks the one-way dependencies of the sources under ROOT by their #include lines:
#   util <- algo/core <- mesh <- candidates <- arrangement <- solve <- pipeline <- output   (algo/)
#   util <- engine;   algo + engine <- app/scene <- app/viewer <- app/cli
# A part may include itself and the parts below it, nothing else. Prints every back edge as
# "FILE: includes HEADER (PART may not depend on OTHER)" and exits 1 when there is one.
# Usage: check_layering.sh ROOT        With --self-test: checks that a planted back edge is found.
set -u
if [ "${1:-}" = "--self-test" ]; then
  tmp=$(mktemp -d)
  mkdir -p "$tmp/algo/mesh" "$tmp/algo/solve"
  printf '#include "algo/solve/solver.h"\n' >"$tmp/algo/mesh/bad.cpp"
  printf '#include "algo/mesh/mesh.h"\n' >"$tmp/algo/solve/good.cpp"
  if sh "$0" "$tmp" >"$tmp/out.txt"; then
    echo "self-test: the planted back edge algo/mesh -> algo/solve was not found"
    rm -rf "$tmp"
    exit 1
  fi
  if ! grep -q 'algo/mesh/bad.cpp: includes algo/solve/solver.h' "$tmp/out.txt"; then
    echo "self-test: the back edge was not named:"; cat "$tmp/out.txt"
    rm -rf "$tmp"
    exit 1
  fi
  if grep -q good.cpp "$tmp/out.txt"; then
    echo "self-test: a downward include was reported:"; cat "$tmp/out.txt"
    rm -rf "$tmp"
    exit 1
  fi
  rm -rf "$tmp"
  echo "self-test passed"
  exit 0
fi
root=${1:?usage: check_layering.sh ROOT}
cd "$root" || exit 2

# The parts a part may include, besides itself.
allowed() {
  case "$1" in
    util) echo "" ;;
    algo/core) echo "util" ;;
    algo/mesh) echo "util algo/core" ;;
    algo/candidates) echo "util algo/core algo/mesh" ;;
    algo/arrangement) echo "util algo/core algo/mesh algo/candidates" ;;
    algo/solve) echo "util algo/core algo/mesh algo/candidates algo/arrangement" ;;
    algo/pipeline) echo "util algo/core algo/mesh algo/candidates algo/arrangement algo/solve" ;;
    algo/output) echo "util algo/core algo/mesh algo/candidates algo/arrangement algo/solve algo/pipeline" ;;
    engine) echo "util" ;;
    app/scene) echo "util algo engine" ;;
    app/viewer) echo "util algo engine app/scene" ;;
    app/cli | app/no_viewer) echo "util algo engine app/scene app/viewer" ;;
    *) echo "?" ;;
  esac
}

# The part a path belongs to.
partOf() {
  case "$1" in
    util/*) echo util ;;
    algo/*/*) echo "$1" | cut -d/ -f1-2 ;;
    engine/*) echo engine ;;
    app/*/*) echo "$1" | cut -d/ -f1-2 ;;
    *) echo "" ;;
  esac
}

status=0
for f in $(find util algo engine app -name '*.h' -o -name '*.cpp' 2>/dev/null | sort); do
  part=$(partOf "$f")
  [ -n "$part" ] || continue
  ok=$(allowed "$part")
  for inc in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f"); do
    other=$(partOf "$inc")
    [ -n "$other" ] || continue # a header of the same folder, a system header
    [ "$other" = "$part" ] && continue
    pass=0
    for a in $ok; do
      case "$other" in
        "$a" | "$a"/*) pass=1 ;;
      esac
    done
    if [ $pass -eq 0 ]; then
      echo "$f: includes $inc ($part may not depend on $other)"
      status=1
    fi
  done
done
[ $status -eq 0 ] && echo "no back edge"
exit $status
