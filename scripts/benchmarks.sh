#!/usr/bin/env bash
# Regenerates the measured tables of docs/benchmarks.md as Markdown on stdout, with the commands and options the
# recorded tables were measured with. Each part runs one measurement at a time; the long parts (solver, closed)
# take tens of minutes, so run them on an otherwise idle machine.
#
# usage: scripts/benchmarks.sh [--build DIR] [--meshes DIR] [--only REGEX] [PART...]
#   PART: stages, solver, threads, closed, extended, zigzag, checks, overlaps, open, components, lengths (default: all of
#         them, in that order)
#   --build DIR   a Release build folder with quadlayout, bench_stages and bench_solver (default build/)
#   --meshes DIR  the real meshes (default ../shared/meshes, relative to the project root)
#   --only REGEX  for a quick check: only the meshes whose names match REGEX (an extended regex; for the two
#                 benchmark programs it replaces the recorded filter); parts without such a mesh are left out
set -euo pipefail
source "$(dirname "$0")/common.sh"

build="$QL_ROOT/build"
meshes="$QL_ROOT/../shared/meshes"
only=""
parts=()
while [ $# -gt 0 ]; do
  case "$1" in
  --build) build="$(cd "$2" && pwd)"; shift 2 ;;
  --meshes) meshes="$2"; shift 2 ;;
  --only) only="$2"; shift 2 ;;
  -h | --help) sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  stages | solver | threads | closed | extended | zigzag | checks | overlaps | open | components | lengths) parts+=("$1"); shift ;;
  *) echo "benchmarks.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[ ${#parts[@]} -gt 0 ] || parts=(stages solver threads closed extended zigzag checks overlaps open components lengths)
[ -d "$meshes" ] || { echo "benchmarks.sh: no meshes folder '$meshes'" >&2; exit 2; }
meshes="$(cd "$meshes" && pwd)"
for exe in quadlayout bench_stages bench_solver; do
  [ -x "$build/$exe" ] || { echo "benchmarks.sh: $build/$exe is missing (build it: cmake --build build --target $exe)" >&2; exit 2; }
done
ql="$build/quadlayout"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# The recorded mesh sets (a name pattern for the benchmark programs, file lists for quadlayout).
stages_filter='20k|cube|igea_qf_200k|fandisk_quad|bunny_quad'
threads_filter='bunny_qf_1k|model6_quadwild|spot_catmullclark_L2'
families_filter='_20k|_22k'
checks_filter='20k|_5k|1k|quad'
solver_filter='default_blob|torus|botijo|bumpycube|cup_qf_1k|duck_miq_8|fandisk_qf_1k|fandisk_quad|igea_qf_1k|igea_qf_20k|igea_qf_5k|joint_qf_2k|maxplanck_qf_1k|fandisk_bommes|joint_quadwild_5k'

# Prints the files among the arguments whose names match --only (all of them without --only).
selected() {
  local f
  for f in "$@"; do
    [ -e "$f" ] || continue
    if [ -z "$only" ] || basename "$f" | grep -q -E "$only"; then echo "$f"; fi
  done
}

# A benchmark filter: the recorded one, or --only instead.
bench_filter() {
  if [ -z "$only" ]; then echo "$1"; else echo "$only"; fi
}

# Seconds since the epoch, with nanoseconds; the seconds from $1 to $2.
now() { date +%s.%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.3f", b - a }'; }

# One solve report (JSON on stdin) as section.key=value lines, e.g. solver.status=optimal.
report_fields() {
  awk '/^  "[a-z_]+": \{/ { s = $1; gsub(/[":]/, "", s) }
       /^    "[a-z_0-9]+": [^{]/ { k = $1; gsub(/[":]/, "", k); v = $2; gsub(/[",]/, "", v); print s "." k "=" v }'
}

# Google Benchmark CSV on stdin -> the Markdown table of `kind` (stages or solver).
csv_table() {
  awk -F, -v kind="$1" '
    function unq(s) { gsub(/"/, "", s); return s }
    function name(s) {
      s = unq(s); sub(/^[a-z_]+\//, "", s); sub(/\/iterations:1$/, "", s); sub(/\.obj$/, "", s)
      if (s == "default_blob") return "default blob"
      if (s == "torus_defects") return "torus with defects"
      if (s ~ /^generated_cube_408/) return "generated cube 408 x 408 per face"
      return s
    }
    function lim(ok, x) { return ok ? sprintf("%.1f", x) : sprintf("> %.0f (limit)", x) }
    function ratio(ok, x) { return ok ? sprintf("%.1f", x) : sprintf("> %.1f", x) }
    NR == 1 { for (i = 1; i <= NF; ++i) col[unq($i)] = i; next }
    $0 !~ /^"/ { next }
    kind == "stages" {
      t = $col["topology_ms"]; n = $col["initial_ms"]; s = $col["sta_ms"]
      printf "| %s | %d | %.1f | %.1f | %.1f | %.1f | %d | %.1f | %.2f |\n", name($1), $col["faces"], t, n, s,
             t + n + s, $col["candidates"], $col["mesh_MB"], $col["peak_over_mesh"]
    }
    kind == "solver" {
      b = $col["bnb_optimal"] + 0; g = $col["glpk_optimal"] + 0; same = $col["same_energy"] + 0
      printf "| %s | %d | %s | %s | %s | %s | %s | %.1f | %.1f |\n", name($1), $col["N2"], lim(b, $col["bnb_ms"]),
             lim(g, $col["glpk_ms"]), ratio(b && g, $col["glpk_over_bnb"]), ratio(b && g, $col["glpk_over_bnb_solve"]),
             (same > 0 ? "yes" : (same == 0 ? "no" : "-")), $col["pipeline_ms"], $col["resolve_alpha2_ms"]
    }
    kind == "candidates" {
      s = unq($1); sub(/\/iterations:1$/, "", s); f = s; sub(/^.*\//, "", f); sub(/\/[a-z]+$/, "", s)
      printf "| %s | %s | %d | %d | %d | %.0f | %.0f | %.0f | %s | %d |\n", name(s), f, $col["candidates"],
             $col["immersed"], $col["zigzag"], $col["stages_ms"], $col["last_improvement_ms"], $col["solve_ms"], ($col["optimal"] + 0 > 0 ? "yes" : "no"),
             $col["N2"]
    }
    kind == "check" {
      printf "| %s | %d | %.3f |\n", name($1), $col["crossings"], $col["real_time"]
    }
    kind == "overlaps" {
      printf "| %s | %d | %d | %d | %.1f | %.1f |\n", name($1), $col["threads"], $col["candidates"], $col["pairs"],
             $col["real_time"], $col["peak_MB"]
    }
    kind == "threads" {
      s = unq($1); sub(/\/iterations:1$/, "", s); t = s; sub(/^.*\//, "", t); sub(/\/[0-9]+$/, "", s)
      printf "| %s | %d | %d | %.0f | %.0f |\n", name(s), t, $col["nodes"], $col["solve_ms"], $col["nodes_per_s"]
    }'
}

# The table of bench_stages' family $1 (stages: the paper's candidates, extended or zigzag: --candidates $1), titled
# $2.
stages_table() {
  local filter
  filter="^$1/.*($(bench_filter "$stages_filter"))"
  echo "### $2 (bench_stages)"
  echo
  echo "\`./build/bench_stages --benchmark_filter='$filter' --benchmark_min_time=0.1\`"
  echo
  echo "| mesh | quads | topology | initial | STA sweep | total | candidates | mesh MB | peak / mesh |"
  echo "|:---|---:|---:|---:|---:|---:|---:|---:|---:|"
  "$build/bench_stages" --benchmark_filter="$filter" --benchmark_min_time=0.1 --benchmark_format=csv 2>/dev/null |
    csv_table stages
  echo
}

part_stages() { stages_table stages "Stages"; }

part_solver() {
  local filter
  filter="^solver/.*($(bench_filter "$solver_filter"))"
  echo "### Solver (bench_solver)"
  echo
  echo "\`QL_BENCH_TIME_LIMIT=10 ./build/bench_solver --benchmark_filter='$filter'\`"
  echo
  echo "| mesh | N2 | bnb (ms) | GLPK no-good (ms) | GLPK / bnb | solvers alone: GLPK / bnb | same energy | pipeline (ms) | re-solve (ms) |"
  echo "|:---|---:|---:|---:|---:|---:|:---:|---:|---:|"
  QL_BENCH_TIME_LIMIT=10 "$build/bench_solver" --benchmark_filter="$filter" --benchmark_format=csv 2>/dev/null |
    csv_table solver
  echo
}

# Per mesh: `solve F --time-limit 10 --no-timings`, its report's counts and the wall time (loading included).
solve_rows() {
  local f t0 t1 name
  for f in "$@"; do
    name="$(basename "$f" .obj)"
    t0="$(now)"
    if ! "$ql" solve "$f" --candidates paper --time-limit 10 --no-timings >"$work/report.json" 2>"$work/err.txt"; then
      echo "| $name | $(head -n 1 "$work/err.txt") |"
      continue
    fi
    t1="$(now)"
    report_fields <"$work/report.json" | awk -F= -v name="$name" -v wall="$(seconds "$t0" "$t1")" '
      { v[$1] = $2 }
      END {
        printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %.2f |\n", name, v["mesh.irregular_vertices"],
               v["candidates.count"], v["initial.patches"], v["layout.patches"], v["solver.status"], v["solver.nodes"],
               v["solver.gap"], v["layout.energy"], wall
      }'
  done
}

part_threads() {
  local filter
  filter="^threads/.*($(bench_filter "$threads_filter"))"
  echo "### Threads (bench_solver)"
  echo
  echo "\`QL_BENCH_NODES=60000 ./build/bench_solver --benchmark_filter='$filter'\`"
  echo
  echo "| mesh | threads | nodes | solve (ms) | nodes / s |"
  echo "|:---|---:|---:|---:|---:|"
  QL_BENCH_NODES=60000 "$build/bench_solver" --benchmark_filter="$filter" --benchmark_format=csv 2>/dev/null |
    csv_table threads
  echo
}

part_closed() {
  mapfile -t files < <(selected "$meshes"/*.obj)
  [ ${#files[@]} -gt 0 ] || return 0
  echo "### Every closed mesh with a 10 s limit"
  echo
  echo "\`./build/quadlayout table F... --candidates paper --time-limit 10\` over the closed meshes of \`../shared/meshes\`:"
  echo
  "$ql" table "${files[@]}" --candidates paper --time-limit 10
  echo
  echo "\`./build/quadlayout solve F --candidates paper --time-limit 10 --no-timings\` for each of them, one at a time (wall time"
  echo "includes loading; gap in energy units):"
  echo
  echo "| mesh | irregular | candidates | N1 | N2 | status | nodes | gap | energy | wall (s) |"
  echo "|:---|---:|---:|---:|---:|:---|---:|---:|---:|---:|"
  solve_rows "${files[@]}"
  echo
}

part_extended() {
  local filter
  stages_table extended "Extended candidates: stages"
  filter="^candidates/.*($(bench_filter "$families_filter"))"
  echo "### Extended candidates: solves at 20k quads (bench_solver)"
  echo
  echo "\`QL_BENCH_TIME_LIMIT=10 ./build/bench_solver --benchmark_filter='$filter'\` (every core; last"
  echo "improvement: when the solve found the layout it ends with)"
  echo
  echo "| mesh | family | candidates | immersed | zig-zag | stages (ms) | last improvement (ms) | solve (ms) | optimal | N2 |"
  echo "|:---|:---|---:|---:|---:|---:|---:|---:|:---:|---:|"
  QL_BENCH_TIME_LIMIT=10 "$build/bench_solver" --benchmark_filter="$filter" --benchmark_format=csv 2>/dev/null |
    csv_table candidates
  echo
  family_closed_table extended "Extended candidates"
}

# The table of every closed mesh with --candidates $1 and a 10 s limit, titled "$2: every closed mesh ...".
family_closed_table() {
  mapfile -t files < <(selected "$meshes"/*.obj)
  [ ${#files[@]} -gt 0 ] || return 0
  echo "### $2: every closed mesh with a 10 s limit"
  echo
  echo "\`./build/quadlayout table F... --candidates $1 --time-limit 10\` over the closed meshes of"
  echo "\`../shared/meshes\`:"
  echo
  "$ql" table "${files[@]}" --candidates "$1" --time-limit 10
  echo
}

part_zigzag() {
  stages_table zigzag "Zig-zag candidates: stages"
  stages_table zigzag_cores "Zig-zag candidates: stages on every core"
  family_closed_table zigzag "Zig-zag candidates"
}

part_checks() {
  local filter
  filter="^check/.*($(bench_filter "$checks_filter"))"
  echo "### Validity checks (bench_solver)"
  echo
  echo "\`./build/bench_solver --benchmark_filter='$filter' --benchmark_min_time=0.5\`"
  echo
  echo "| mesh | crossings | ms |"
  echo "|:---|---:|---:|"
  "$build/bench_solver" --benchmark_filter="$filter" --benchmark_min_time=0.5 --benchmark_format=csv 2>/dev/null |
    csv_table check
  echo
}

part_overlaps() {
  local filter
  filter="^overlaps(_cores)?/.*($(bench_filter "$stages_filter"))"
  echo "### Overlap pairs (bench_stages)"
  echo
  echo "\`./build/bench_stages --benchmark_filter='$filter' --benchmark_min_time=0.1\`"
  echo
  echo "| mesh | threads | candidates | pairs | ms | peak MB |"
  echo "|:---|---:|---:|---:|---:|---:|"
  "$build/bench_stages" --benchmark_filter="$filter" --benchmark_min_time=0.1 --benchmark_format=csv 2>/dev/null |
    csv_table overlaps
  echo
}

part_open() {
  mapfile -t files < <(selected "$meshes"/open/*.obj)
  [ ${#files[@]} -gt 0 ] || return 0
  echo "### Open meshes"
  echo
  echo "\`./build/quadlayout table ../shared/meshes/open/*.obj --candidates paper --time-limit 10\`"
  echo
  "$ql" table "${files[@]}" --candidates paper --time-limit 10
  echo
}

# Writes the OBJ meshes given after the output file into it, side by side (each shifted along x past the ones
# before it, its vertex indices offset): one mesh of several connected components.
side_by_side() {
  local out="$1" base=0 offset=0 f lo hi n
  shift
  : >"$out"
  for f in "$@"; do
    read -r lo hi n < <(awk '/^v / { if (n == 0 || $2 < lo) lo = $2; if (n == 0 || $2 > hi) hi = $2; ++n }
                             END { printf "%.17g %.17g %d\n", lo, hi, n }' "$f")
    awk -v dx="$(awk -v o="$offset" -v l="$lo" 'BEGIN { printf "%.17g", o - l }')" -v base="$base" '
      /^v / { printf "v %.17g %s %s\n", $2 + dx, $3, $4; next }
      /^f / { line = "f"; for (i = 2; i <= NF; ++i) { split($i, p, "/"); line = line " " (p[1] + base) }; print line }' \
      "$f" >>"$out"
    offset="$(awk -v o="$offset" -v l="$lo" -v h="$hi" 'BEGIN { printf "%.17g", o + 1.1 * (h - l) }')"
    base=$((base + n))
  done
}

part_components() {
  local set files name t0 t1
  local sets=("duck_miq_8_quad igea_qf_1k" "duck_miq_8_quad cup_qf_1k igea_qf_1k")
  local printed=0
  for set in "${sets[@]}"; do
    files=()
    for name in $set; do files+=("$meshes/$name.obj"); done
    [ -z "$only" ] || echo "$set" | grep -q -E "$only" || continue
    if [ $printed -eq 0 ]; then
      echo "### Several components"
      echo
      echo "\`./build/quadlayout solve F --candidates paper --time-limit 30 --no-timings\`, F the meshes side by side in one OBJ:"
      echo
      echo "| meshes | components | status | nodes | gap | energy | wall (s) |"
      echo "|:---|---:|:---|---:|---:|---:|---:|"
      printed=1
    fi
    side_by_side "$work/side_by_side.obj" "${files[@]}"
    t0="$(now)"
    "$ql" solve "$work/side_by_side.obj" --candidates paper --time-limit 30 --no-timings >"$work/report.json"
    t1="$(now)"
    report_fields <"$work/report.json" | awk -F= -v name="${set// / + }" -v wall="$(seconds "$t0" "$t1")" '
      { v[$1] = $2 }
      END {
        printf "| %s | %s | %s | %s | %s | %s | %.2f |\n", name, v["mesh.components"], v["solver.status"],
               v["solver.nodes"], v["solver.gap"], v["layout.energy"], wall
      }'
  done
  [ $printed -eq 0 ] || echo
}

part_lengths() {
  mapfile -t files < <(selected "$meshes/fandisk_bommes_quad.obj" "$meshes/botijo_miq_quad.obj")
  [ ${#files[@]} -gt 0 ] || return 0
  echo "### Measured lengths"
  echo
  echo "\`./build/quadlayout solve F --candidates paper --length geometric --time-limit 10\` against the default edge counts:"
  echo
  echo "| mesh | length | status | N2 | energy |"
  echo "|:---|:---|:---|---:|---:|"
  local f mode
  for f in "${files[@]}"; do
    for mode in geometric edges; do
      "$ql" solve "$f" --candidates paper --length "$mode" --time-limit 10 --no-timings | report_fields |
        awk -F= -v name="$(basename "$f" .obj)" -v mode="$mode" '
          { v[$1] = $2 }
          END { printf "| %s | %s | %s | %s | %s |\n", name, mode, v["solver.status"], v["layout.patches"], v["layout.energy"] }'
    done
  done
  echo
}

echo "## Measured at $(git -C "$QL_ROOT" rev-parse --short HEAD) on $(date -u +%Y-%m-%d)"
echo
echo "$(nproc) cores, $(awk '/MemTotal/ { printf "%.0f GiB", $2 / 1048576 }' /proc/meminfo),"\
  "$(. /etc/os-release && echo "$PRETTY_NAME"); build: $(grep -m1 CMAKE_BUILD_TYPE: "$build/CMakeCache.txt" | cut -d= -f2)"
echo
for p in "${parts[@]}"; do
  "part_$p"
done
