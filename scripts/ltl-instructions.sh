#!/usr/bin/env bash
# Instructions executed per formula by the LTL benchmark, deterministic
# (callgrind; no timing noise): one profile dump before each call of
# vrpc::automata::translate, so part k + 2 covers formula k (plus parsing
# the next one; before 6818dfa, the last formula of a suite also covered the
# suite's summary line: ~60,000 instructions of printf). Prints, per suite, the median count (the same element as
# bench_ltl's median: sorted[n / 2]), the sum over the 11 formulas around it,
# and the largest count.
#
#   scripts/ltl-instructions.sh [build/bin/bench_ltl] [--show]
#
# --show also lists the formulas around the median of paper and robotics.
# Needs valgrind (`apt-get install valgrind`; the build and the tests do not)
# and ~30 s.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bin/bench_ltl
show=0
for a in "$@"; do
  case "$a" in
    --show) show=1 ;;
    *) bin="$a" ;;
  esac
done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out/cg" \
  --dump-before='vrpc::automata::translate(*' "$bin" --runs 1 > /dev/null 2>&1 || true
python3 - "$out" "$show" ../shared/bench/ltl <<'PY'
import glob, os, re, sys
out, show, bench = sys.argv[1], sys.argv[2] == "1", sys.argv[3]
def part(f):
    m = re.search(r"cg\.(\d+)$", f)
    return int(m.group(1)) if m else 10**9  # the final dump has no number
totals = []
for f in sorted(glob.glob(out + "/cg*"), key=part):
    with open(f) as fh:
        for line in fh:
            if line.startswith(("totals:", "summary:")):
                totals.append(int(line.split()[1]))
                break
per = totals[2:]  # part 1: start-up, part 2: the warm-up translation
at = 0
for name, n in [("paper", 2), ("robotics", 72), ("dac", 55), ("families", 115), ("random", 200)]:
    v = per[at:at + n]
    at += n
    s = sorted(v)
    mid = len(s) // 2
    band = sum(s[max(0, mid - 5):mid + 6])
    print(f"{name:9s} n={n:3d} median={s[mid]:9d} band11={band:10d} max={s[-1]:11d}")
    if show and name in ("paper", "robotics"):
        lines = open(os.path.join(bench, name + ".ltl")).read().split("\n")
        order = sorted(range(n), key=lambda k: v[k])
        for r in range(max(0, mid - 6), min(n, mid + 7)):
            k = order[r]
            print(f"    rank {r:2d} {name}[{k}] {v[k]:9d} {lines[k]}")
PY
