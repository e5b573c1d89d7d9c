#!/usr/bin/env bash
# The main job: set up a fresh Debian 12 machine, build, and run the hospital
# mission through the pipeline that exists today: check and translate it,
# then plan it on its map into a mission bundle and verify the bundle
# independently (the simulator joins with the runtime issue).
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
echo
echo "== vrpc compile specs/hospital.mission -o build/hospital.bundle.json"
build/bin/vrpc compile specs/hospital.mission -o build/hospital.bundle.json
echo
echo "== vrpc verify build/hospital.bundle.json"
build/bin/vrpc verify build/hospital.bundle.json
