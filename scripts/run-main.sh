#!/usr/bin/env bash
# The main job: set up a fresh Debian 12 machine, build, and run the hospital
# mission through the whole pipeline: check, compile into a bundle, verify
# the bundle, execute it in the simulator on the paper's scenario, re-check
# the executed trace, and draw both as HTML reports.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
V=build/bin/vrpc
step() { echo; echo "== $*"; "$@"; }
step $V check specs/hospital.mission
step $V compile specs/hospital.mission -o build/hospital.bundle.json
step $V verify build/hospital.bundle.json
step $V run build/hospital.bundle.json --scenario examples/scenarios/hospital_paper.yaml \
  --log build/hospital.run.jsonl
step $V verify --trace build/hospital.run.jsonl --bundle build/hospital.bundle.json
step $V report build/hospital.bundle.json -o build/report-hospital
step $V report build/hospital.run.jsonl --bundle build/hospital.bundle.json -o build/report-hospital-run
echo
echo "Open build/report-hospital/index.html and build/report-hospital-run/index.html in a browser."
