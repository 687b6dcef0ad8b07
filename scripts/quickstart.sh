#!/usr/bin/env bash
# flexwave quick start on a fresh Debian 12 machine (run as root).
#   bash scripts/quickstart.sh run  [ARGS...]  install what is missing, build (Release), run the
#                                              default case (flexwave run ARGS...)
#   bash scripts/quickstart.sh test            same set-up, then the whole test suite (ctest, every
#                                              label) and the unit tests under ASan + UBSan
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$here"
mode=${1:-run}
shift || true
jobs=$(nproc 2>/dev/null || echo 2)

packages=(build-essential cmake pkg-config git
  libeigen3-dev libspectra-dev libsuitesparse-dev libopenblas-dev liblapacke-dev
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libgtest-dev libgmock-dev
  calculix-ccx coinor-libipopt-dev libosmesa6-dev libcairo2-dev fonts-dejavu-core libassimp-dev
  libnetcdf-dev)

install_missing() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    echo "== installing: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "== all Debian packages present"
  fi
}

build() {  # build DIR [cmake args...]
  local dir=$1; shift
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build "$dir" -j "$jobs"
}

step_start=$(date +%s)
step_done() {  # step_done NAME: the seconds since the last step (docs/PERFORMANCE.md, "CI time")
  local now; now=$(date +%s)
  echo "== step time: $1 $((now - step_start)) s"
  step_start=$now
}

install_missing
step_done "packages"
case "$mode" in
  run)
    build build
    ./build/flexwave run "$@"
    ;;
  test)
    build build
    step_done "release build"
    (cd build && ctest --output-on-failure -j "$jobs" --timeout 1500)
    step_done "ctest (every label)"
    echo "== unit tests under AddressSanitizer + UndefinedBehaviorSanitizer"
    # -g1: line tables only (enough for the sanitizers' stack traces), a smaller and faster build.
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" -DFLEXWAVE_SANITIZE=ON \
      -DFLEXWAVE_BUILD_BENCH=OFF >/dev/null
    cmake --build build-asan -j "$jobs" --target flexwave_unit_tests
    step_done "sanitizer build"
    (cd build-asan && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j "$jobs" -L unit)
    step_done "sanitizer unit tests"
    ;;
  *)
    echo "usage: bash scripts/quickstart.sh run|test" >&2
    exit 2
    ;;
esac
