#!/bin/sh
# coverage.sh BUILD - line coverage per source file from the gcov counters that
# `make coverage` left in BUILD (the tests built with --coverage): one line per
# src/*/*.c file, executed lines / lines with code, then the total.  Lines
# gcov counts as code only (blank lines, comments and declarations are not).
build=${1:-build/coverage}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf '%-34s %7s %7s %7s\n' file lines run cover
total=0; run=0
for src in $(ls src/*/*.c | sort); do
  obj=$build/${src%.c}.o
  gcda=$build/${src%.c}.gcda
  if [ ! -f "$gcda" ]; then
    # never executed: every line with code is missed (gcov reads the .gcno)
    [ -f "$build/${src%.c}.gcno" ] || continue
  fi
  line=$(cd "$out" && gcov -n -o "$OLDPWD/$(dirname "$obj")" "$OLDPWD/$src" 2>/dev/null |
         awk -v f="$src" 'index($0, "File '\''") == 1 { cur = $0 }
                          /^Lines executed:/ && index(cur, f "'\''") { sub(/^Lines executed:/, ""); print; exit }')
  # "85.00% of 200"
  pct=${line%%%*}; n=${line##* of }
  [ -n "$line" ] || { pct=0; n=0; }
  hit=$(awk -v p="$pct" -v n="$n" 'BEGIN { printf "%d", p * n / 100 + 0.5 }')
  total=$((total + n)); run=$((run + hit))
  printf '%-34s %7d %7d %6.1f%%\n' "$src" "$n" "$hit" "$pct"
done
printf '%-34s %7d %7d %6.1f%%\n' total "$total" "$run" "$(awk -v r=$run -v t=$total 'BEGIN { print t ? 100 * r / t : 0 }')"
