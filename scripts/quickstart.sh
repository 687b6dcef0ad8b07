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
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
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

install_missing
case "$mode" in
  run)
    build build
    ./build/flexwave run "$@"
    ;;
  test)
    build build
    (cd build && ctest --output-on-failure -j "$jobs" --timeout 1500)
    echo "== unit tests under AddressSanitizer + UndefinedBehaviorSanitizer"
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLEXWAVE_SANITIZE=ON -DFLEXWAVE_BUILD_BENCH=OFF >/dev/null
    cmake --build build-asan -j "$jobs" --target flexwave_unit_tests
    (cd build-asan && ASAN_OPTIONS=detect_leaks=1 ctest --output-on-failure -j "$jobs" -L unit)
    ;;
  *)
    echo "usage: bash scripts/quickstart.sh run|test" >&2
    exit 2
    ;;
esac
