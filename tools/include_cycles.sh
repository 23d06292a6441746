#!/bin/sh
# include_cycles.sh - the files of src/ that call each other in a loop.
#
#   tools/include_cycles.sh [BUILD]      (BUILD: the build directory, default build)
#
# From the objects (nm): which file defines each external symbol and which
# files use it gives an edge "user -> definer" per symbol.  Files that reach
# each other through such edges form a loop (a strongly connected component);
# each loop is printed with the symbols on its edges.  The headers of src/
# (those that a .c includes with "...") add their edges too: a header belongs
# to the .c of the same name, so an include of it is a use of that file.
#
# Exit 0 when there is no loop, 1 when there is one (the loops are listed), 2
# when the objects are missing (build them first: make).
set -u
BUILD=${1:-build}
objs=$(find "$BUILD/src" -name '*.o' 2>/dev/null | sort)
if [ -z "$objs" ]; then
  echo "include_cycles: no objects under $BUILD/src (run make first)" >&2
  exit 2
fi
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT

# symbol definitions and uses: "D file sym" and "U file sym", from one nm of
# every object whose source is still there (nm -A: "OBJECT:VALUE TYPE NAME",
# VALUE blank for an undefined symbol; one nm per object cost 50 ms each)
live=
for o in $objs; do
  f=${o#"$BUILD"/}
  f=${f%.o}.c
  [ -f "$f" ] && live="$live $o" # else the object of a source that is gone
done
if [ -n "$live" ]; then
  nm -A $live | awk -v b="$BUILD/" '
    { o = $0; sub(/:.*/, "", o); f = substr(o, length(b) + 1); sub(/\.o$/, ".c", f); sub(/^[^:]*:/, "") }
    $1 == "U" { print "U", f, $2; next }
    NF == 3 && $2 ~ /^[TDBRCGSVW]$/ { print "D", f, $3 }'
fi >"$tmp/syms"

# includes of private headers: "I file header.c" when src/DIR/header.h has a .c twin
for c in $(find src -name '*.c' | sort); do
  d=${c%/*}
  sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)\.h".*/\1/p' "$c" | while read -r h; do
    [ -f "$d/$h.c" ] && [ "$d/$h.c" != "$c" ] && echo "I $c $d/$h.c"
  done
done >"$tmp/incs"

awk '
  FNR == 1 { file++ }
  file == 1 && $1 == "D" { def[$3] = $2; files[$2] = 1; next }
  file == 1 && $1 == "U" { use[++nu] = $2 " " $3; files[$2] = 1; next }
  file == 2 { k = $2 SUBSEP $3; e = (k in edge) ? edge[k] " #include" : "#include"; edge[k] = e; files[$2] = 1; files[$3] = 1 }
  END {
    for (i = 1; i <= nu; i++) {
      split(use[i], p, " ")
      if (!(p[2] in def) || def[p[2]] == p[1]) continue
      k = p[1] SUBSEP def[p[2]]
      e = (k in edge) ? edge[k] " " p[2] : p[2]  # (read before the store: awk may create edge[k] first)
      edge[k] = e
    }
    n = 0
    for (f in files) name[++n] = f
    # sort the names (insertion sort: a few hundred files at most)
    for (i = 2; i <= n; i++) { v = name[i]; for (j = i - 1; j > 0 && name[j] > v; j--) name[j + 1] = name[j]; name[j + 1] = v }
    for (i = 1; i <= n; i++) idx[name[i]] = i
    for (k in edge) { split(k, p, SUBSEP); r[idx[p[1]], idx[p[2]]] = 1 }
    # reachability (Floyd-Warshall on booleans)
    for (m = 1; m <= n; m++)
      for (i = 1; i <= n; i++)
        if ((i, m) in r)
          for (j = 1; j <= n; j++)
            if ((m, j) in r) r[i, j] = 1
    loops = 0
    for (i = 1; i <= n; i++) {
      if (i in done || !((i, i) in r)) continue
      loops++
      members = ""
      for (j = i; j <= n; j++)
        if (j == i || (((i, j) in r) && ((j, i) in r))) { done[j] = 1; comp[j] = loops; members = members (members ? " " : "") name[j] }
      printf "loop %d: %s\n", loops, members
      for (a = i; a <= n; a++)
        for (b = i; b <= n; b++)
          if (comp[a] == loops && comp[b] == loops && a != b && ((name[a] SUBSEP name[b]) in edge))
            printf "    %s -> %s: %s\n", name[a], name[b], edge[name[a] SUBSEP name[b]]
    }
    if (loops == 0) print "include_cycles: no loop between the files of src/"
    exit loops ? 1 : 0
  }' "$tmp/syms" "$tmp/incs"
