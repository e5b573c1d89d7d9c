#!/usr/bin/env bash
# Runs one golden CLI case (see CMakeLists.txt); --update rewrites its expectations.
set -uo pipefail
update=0
if [ "${1:-}" = "--update" ]; then update=1; shift; fi
vrpc="$1"; dir="$2"
args=$(cat "$dir/cmd")
out=$(mktemp); err=$(mktemp)
trap 'rm -f "$out" "$err"' EXIT
eval "\"$vrpc\" $args" >"$out" 2>"$err" </dev/null
code=$?
mask() { sed -E 's/[0-9]+(\.[0-9]+)?(e-?[0-9]+)? (ms|us|s)\b/N \3/g' "$1"; }
if [ $update = 1 ]; then
  echo "$code" > "$dir/exit"; mask "$out" > "$dir/stdout"; mask "$err" > "$dir/stderr"
  echo "updated $dir (exit $code)"; exit 0
fi
fail=0
want=$(cat "$dir/exit")
if [ "$code" != "$want" ]; then echo "exit code $code, expected $want"; fail=1; fi
for s in stdout stderr; do
  [ -f "$dir/$s" ] || continue
  f=$out; [ $s = stderr ] && f=$err
  if ! diff -u "$dir/$s" <(mask "$f"); then echo "($s differs)"; fail=1; fi
done
if [ $fail = 1 ]; then echo "--- stderr was:"; cat "$err"; fi
exit $fail
