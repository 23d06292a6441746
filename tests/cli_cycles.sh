# tools/include_cycles.sh finds the loops between the files of a source tree
# and only those.  Oracle: small trees built here whose loops are known: two
# files calling each other (a loop of two), three in a ring (a loop of three),
# a file that includes the private header of another that calls it back, and
# a chain with no loop (exit 0, nothing listed).
. tests/cli_lib.sh
need nm binutils || { finish cli_cycles; exit; }
script=$(pwd)/tools/include_cycles.sh
CC=${CC:-cc}

# tree NAME FILE:BODY...: src/m/FILE.c of each BODY, compiled into NAME/build
tree() {
  name=$1; shift
  mkdir -p "$tmp/$name/src/m" "$tmp/$name/build/src/m"
  for spec in "$@"; do
    f=${spec%%:*}
    printf '%s\n' "${spec#*:}" >"$tmp/$name/src/m/$f.c"
  done
  (cd "$tmp/$name" && for c in src/m/*.c; do
     $CC -c -Isrc/m "$c" -o "build/${c%.c}.o" || exit 1
   done)
}

# two files calling each other
tree two 'a:int b(void); int a(void) { return b(); }' 'b:int a(void); int b(void) { return a() + 1; }' \
  'c:int a(void); int c(void) { return a(); }'
(cd "$tmp/two" && sh "$script" build >"$tmp/out" 2>&1); rc=$?
check "a loop of two: exit 1 (rc $rc)" [ "$rc" -eq 1 ]
has "$tmp/out" "loop 1: src/m/a.c src/m/b.c"
has "$tmp/out" "src/m/a.c -> src/m/b.c: b"
has "$tmp/out" "src/m/b.c -> src/m/a.c: a"
lacks "$tmp/out" "src/m/c.c ->"
lacks "$tmp/out" "loop 2"

# three in a ring
tree ring 'x:int y(void); int x(void) { return y(); }' 'y:int z(void); int y(void) { return z(); }' \
  'z:int x(void); int z(void) { return x(); }'
(cd "$tmp/ring" && sh "$script" build >"$tmp/out" 2>&1); rc=$?
check "a ring of three: exit 1 (rc $rc)" [ "$rc" -eq 1 ]
has "$tmp/out" "loop 1: src/m/x.c src/m/y.c src/m/z.c"

# an include one way, a call the other
mkdir -p "$tmp/inc/src/m"
printf 'int p(void);\n' >"$tmp/inc/src/m/p.h"
tree inc 'p:int q(void); int p(void) { return q(); }' 'q:#include "p.h"
int q(void) { return 2; }'
(cd "$tmp/inc" && sh "$script" build >"$tmp/out" 2>&1); rc=$?
check "an include and a call back: exit 1 (rc $rc)" [ "$rc" -eq 1 ]
has "$tmp/out" "src/m/q.c -> src/m/p.c: #include"

# a chain: no loop
tree chain 'a:int b(void); int a(void) { return b(); }' 'b:int c(void); int b(void) { return c(); }' \
  'c:int c(void) { return 3; }'
(cd "$tmp/chain" && sh "$script" build >"$tmp/out" 2>&1); rc=$?
check "a chain: exit 0 (rc $rc)" [ "$rc" -eq 0 ]
has "$tmp/out" "no loop"

# no objects
mkdir -p "$tmp/none/src"
(cd "$tmp/none" && sh "$script" build >"$tmp/out" 2>&1); rc=$?
check "no objects: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
# the real tree (make cycles): no two files of src/ call or include each other in a loop
if [ -d "${BUILD:-build}/src" ] || lacking "no objects in ${BUILD:-build}/src to check for loops (make first)" make; then
  sh "$script" "${BUILD:-build}" >"$tmp/out" 2>&1; rc=$?
  check "src/ has no loop between its files (rc $rc)" [ "$rc" -eq 0 ]
  [ "$rc" -eq 0 ] || cat "$tmp/out"
fi
finish cli_cycles
