#!/usr/bin/env bash
# The main job: set up a fresh Debian 12 machine, build, and run the hospital
# mission through the pipeline that exists today (check + translate; the
# planner and the simulator join as their issues land).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
echo
echo "== vrpc check specs/hospital.mission"
build/bin/vrpc check specs/hospital.mission
echo
echo "== vrpc nba specs/hospital.mission"
build/bin/vrpc nba specs/hospital.mission
