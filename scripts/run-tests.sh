#!/usr/bin/env bash
# Set up a fresh Debian 12 machine, build everything (tests and benchmarks),
# and run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" --timeout 600
