#!/usr/bin/env bash
# The report browser test (ctest: report.browser). Compiles the paper's two
# missions, runs them on their scenarios (kinematic backend), writes the
# bundle and run reports (and those of the committed sample logs), opens them in headless Chromium through Playwright (playwright-core,
# installed here with `npm ci` from the committed lockfile) and checks them;
# screenshots go to WORK/screenshots.
# Usage: run.sh VRPC WORK   (from the repository root)
# Exit: 0 pass, 1 fail, 77 skipped (no chromium).
set -euo pipefail
vrpc="$1"; work="$2"
here="$(cd "$(dirname "$0")" && pwd)"
chromium="${CHROMIUM:-/usr/bin/chromium}"
if [ ! -x "$chromium" ]; then
  echo "SKIP: $chromium not found: the report browser test needs Debian's chromium (scripts/install-deps.sh installs it)"
  exit 77
fi
command -v node >/dev/null && command -v npm >/dev/null ||
  { echo "FAIL: node and npm are needed (scripts/install-deps.sh installs them)"; exit 1; }
mkdir -p "$work"
# npm ci only when the lockfile changed since the last install.
if ! cmp -s "$here/package-lock.json" "$work/package-lock.json" || [ ! -d "$work/node_modules/playwright-core" ]; then
  cp "$here/package.json" "$here/package-lock.json" "$work/"
  (cd "$work" && npm ci --no-audit --no-fund --loglevel=error) ||
    { echo "FAIL: npm ci in $work failed (is the npm registry reachable?)"; rm -f "$work/package-lock.json"; exit 1; }
fi
cp "$here/check.mjs" "$work/"
rm -rf "$work/screenshots"
t0=$(date +%s%N)
args=()
for m in hospital lab; do
  "$vrpc" compile "specs/$m.mission" -q -o "$work/$m.bundle.json" --iterations 20000 >/dev/null
  "$vrpc" report "$work/$m.bundle.json" -q -o "$work/$m"
  args+=("bundle:$m:$work/$m")
  # A live run on the paper's scenario (exit 1 = not completed still logs).
  scenario="examples/scenarios/${m}_paper.yaml"
  rm -f "$work/$m.run.jsonl"
  if [ -f "$scenario" ]; then
    "$vrpc" run "$work/$m.bundle.json" --scenario "$scenario" --log "$work/$m.run.jsonl" >/dev/null || true
    if [ -s "$work/$m.run.jsonl" ]; then
      "$vrpc" report "$work/$m.run.jsonl" --bundle "$work/$m.bundle.json" -q -o "$work/$m-run"
      args+=("run:$m-run:$work/$m-run")
    fi
  fi
done
# The committed sample logs (docs/EVENTLOG.md), each with its bundle.
for log in tests/report/data/*.run.jsonl; do
  [ -f "$log" ] || continue
  name="sample-$(basename "$log" .run.jsonl)-run"
  bundle="${log%.run.jsonl}.bundle.json"
  extra=(); [ -f "$bundle" ] && extra=(--bundle "$bundle")
  "$vrpc" report "$log" "${extra[@]}" -q -o "$work/$name"
  args+=("run:$name:$work/$name")
done
t1=$(date +%s%N)
echo "reports generated in $(( (t1 - t0) / 1000000 )) ms (compiles included)"
node "$work/check.mjs" "$work/screenshots" "${args[@]}"
t2=$(date +%s%N)
echo "browser checks in $(( (t2 - t1) / 1000000 )) ms"
