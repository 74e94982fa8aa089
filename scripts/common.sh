# Shared set-up of run.sh and test.sh: install missing Debian packages, configure and build.
# Sourced, not run. Every step says what it does.

QL_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
QL_PACKAGES=(cmake g++ make pkg-config libopenmesh-dev libeigen3-dev libglm-dev libglfw3-dev libimgui-dev
  libosmesa6-dev liblemon-dev libglpk-dev glpk-utils libgtest-dev libbenchmark-dev libstb-dev xvfb xauth)
QL_JOBS="$(nproc 2>/dev/null || echo 2)"

ql_say() { printf '[quadlayout] %s\n' "$*"; }

# Installs the packages that are missing (as root), or prints the one apt-get line to run and fails.
ql_ensure_packages() {
  local missing=()
  for p in "${QL_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    ql_say "all ${#QL_PACKAGES[@]} Debian packages are installed"
    return 0
  fi
  if [ "$(id -u)" -ne 0 ]; then
    ql_say "missing packages: ${missing[*]}"
    echo "run as root:  apt-get install -y ${missing[*]}"
    exit 1
  fi
  ql_say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# ql_build DIR BUILD_TYPE [extra cmake args...]: configures once, then builds incrementally: everything, or only
# the targets named in QL_BUILD_TARGETS (separated by spaces) when it is set.
ql_build() {
  local dir="$1" type="$2" targets=() t
  shift 2
  for t in ${QL_BUILD_TARGETS:-}; do targets+=(--target "$t"); done
  if [ ! -f "$QL_ROOT/$dir/CMakeCache.txt" ]; then
    ql_say "configuring $type build in $dir/"
    cmake -S "$QL_ROOT" -B "$QL_ROOT/$dir" -DCMAKE_BUILD_TYPE="$type" "$@" >/dev/null
  fi
  ql_say "building $dir/ ($QL_JOBS jobs${QL_BUILD_TARGETS:+: $QL_BUILD_TARGETS})"
  cmake --build "$QL_ROOT/$dir" -j "$QL_JOBS" ${targets[@]+"${targets[@]}"} -- --no-print-directory | grep -v -E '^\[ *[0-9]+%\] (Building|Linking|Built|Generating)|^-- ' || true
  test "${PIPESTATUS[0]}" -eq 0
}
