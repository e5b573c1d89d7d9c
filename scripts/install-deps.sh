#!/usr/bin/env bash
# Installs every Debian 12 package vrpc needs (build, tests, benchmarks,
# fuzzing, and the libraries of the planner/runtime modules). Idempotent:
# does nothing when all packages are already installed.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config clang libclang-rt-14-dev
  # front end and automata
  libbdd-dev libssl-dev nlohmann-json3-dev libcli11-dev libyaml-cpp-dev tao-pegtl-dev graphviz
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # planner / world / runtime / locomotion / vision (ARCHITECTURE.md)
  libeigen3-dev libompl-dev libcgal-dev libfcl-dev libopencv-dev libpng-dev libpcl-dev libqhull-dev
  coinor-libipopt-dev liburdfdom-dev libmujoco-dev libosmesa6-dev libegl-dev libnanoflann-dev darknet
  # report browser test (headless Chromium driven by Playwright, tests/report/browser/)
  chromium nodejs
)
# npm comes with NodeSource's nodejs; Debian's nodejs needs the npm package.
command -v npm >/dev/null 2>&1 || PACKAGES+=(npm)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} package(s): ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
