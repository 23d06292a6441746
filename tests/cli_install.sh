#!/bin/sh
# make install and make uninstall, as a packager and as a user:
#   1. `make install DESTDIR=$stage PREFIX=/usr`: every file where the GNU
#      conventions put it (binary, library, headers, trackaudit.pc, man page,
#      rules, tracks and profiles under share/trackaudit, the docs), nothing
#      else; the installed binary, run from another directory, audits a
#      bundled track (its profile CSV found beside it) exactly as the checkout
#      does, and a user's own file; the installed API is small (issue 27): at
#      most 12 headers, the umbrella <trackaudit.h> including every other one,
#      each compiling on its own, and no global symbol of the installed
#      library without the ta_ prefix; a program that includes <trackaudit.h>
#      builds against the installed library through pkg-config and reproduces
#      the paper's zenith height; `make uninstall` leaves no file behind;
#   2. `make install PREFIX=$prefix` (no DESTDIR): the binary finds its default
#      rules and tracks under the compiled-in data directory with no help, from
#      `/` and from a user's project; TRACKAUDIT_DATA overrides it; errors name
#      the search path; uninstall leaves a user's own file (and says so).
# The installs build in a copy of $BUILD's objects (only datadir.o, which holds
# the data directory, is rebuilt), so the checkout's program is not touched.
. tests/cli_lib.sh
BUILD=${BUILD:-build}
ROOT=$(pwd)
version=$(cat VERSION)

# a build directory of our own, from the checkout's objects (mtimes kept) and
# the SUNDIALS flags they were built with (without sundials.flags, written anew,
# it is newer than every object and all are rebuilt: 14 s of CPU)
mkdir -p "$tmp/build"
for f in src libtrackaudit.a .deps-ok sundials.flags; do
  [ -e "$BUILD/$f" ] && cp -pR "$BUILD/$f" "$tmp/build/"
done
# make as the user types it (a parent make's jobserver is not ours), with the
# optimisation and link flags the objects were built with (make check passes
# them: under make sanitize they are instrumented)
inst() { env -u MAKEFLAGS -u MAKELEVEL -u MFLAGS make --no-print-directory -s -C "$ROOT" BUILD="$tmp/build" \
           ${MAKE_OPT:+OPT="$MAKE_OPT"} ${MAKE_LDFLAGS:+LDFLAGS="$MAKE_LDFLAGS"} "$@"; }

# ---------------------------------------------------------------- 1. DESTDIR
stage=$tmp/stage
inst install DESTDIR="$stage" PREFIX=/usr >"$tmp/log" 2>&1; rc=$?
check "make install DESTDIR PREFIX=/usr (rc $rc: $(tail -3 "$tmp/log"))" [ "$rc" -eq 0 ]
D=$stage/usr/share/trackaudit
for f in bin/trackaudit lib/libtrackaudit.a lib/pkgconfig/trackaudit.pc include/trackaudit/trackaudit.h \
         include/trackaudit/ta_sim.h include/trackaudit/ta_audit.h share/man/man1/trackaudit.1 \
         share/trackaudit/rules/containment.yaml share/trackaudit/rules/homologation.yaml \
         share/trackaudit/tracks/whistler-2010.yaml share/trackaudit/tracks/README.md \
         share/trackaudit/tracks/profiles/whistler-t16-exit.csv \
         share/doc/trackaudit/LICENSE share/doc/trackaudit/README.md share/doc/trackaudit/physics.md; do
  check "installed: /usr/$f" [ -f "$stage/usr/$f" ]
done
check "the binary is executable" [ -x "$stage/usr/bin/trackaudit" ]
n_headers=$(ls include/*.h | wc -l)
check "every header installed ($n_headers)" [ "$(ls "$stage/usr/include/trackaudit" | wc -l)" -eq "$n_headers" ]
# the installed API (issue 27): at most 12 headers, the umbrella includes
# every other one, none names a header that is not installed
I=$stage/usr/include/trackaudit
check "at most 12 installed headers (got $n_headers)" [ "$n_headers" -le 12 ]
for h in "$I"/*.h; do
  b=${h##*/}
  [ "$b" = trackaudit.h ] || check "trackaudit.h includes $b" grep -q "^#include \"$b\"\$" "$I/trackaudit.h"
  for inc in $(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$h"); do
    check "$b includes $inc, which is installed" [ -f "$I/$inc" ]
  done
done
# every global symbol the installed library defines starts with ta_ (nm's
# defined externals: T text, D/B/R/C data, W/V weak, ...); a sanitizer build's
# instrumentation adds its own (__odr_asan.ta_..., __asan_..., __tsan_...), which
# are the compiler's, not the library's
if need nm binutils; then
  bare=$(nm -g --defined-only "$stage/usr/lib/libtrackaudit.a" |
    awk 'NF == 3 && $3 !~ /^ta_/ && $3 !~ /^__(odr_asan|asan|ubsan|tsan|sanitizer)/ { print $3 }' | sort -u)
  check "every global symbol of the installed libtrackaudit.a starts with ta_ ($(echo $bare | cut -c1-200))" \
    [ -z "$bare" ]
  n_ta=$(nm -g --defined-only "$stage/usr/lib/libtrackaudit.a" | awk 'NF == 3 && $3 ~ /^ta_/' | wc -l)
  check "... and it defines some ($n_ta)" [ "$n_ta" -gt 100 ]
fi
check "every rule set installed" [ "$(ls "$D/rules" | wc -l)" -eq "$(ls rules/*.yaml | wc -l)" ]
check "every bundled track installed" [ "$(ls "$D/tracks"/*.yaml | wc -l)" -eq "$(ls tracks/*.yaml | wc -l)" ]
outside=$(cd "$stage" && find . -type f | grep -v '^\./usr/')
check "nothing installed outside PREFIX ($outside)" [ -z "$outside" ]
check "the data files are not executable" sh -c "! find '$D' -type f -perm /111 | grep -q ."
inst install DESTDIR="$stage" PREFIX=/usr >"$tmp/log" 2>&1; rc=$?
check "a second install over the first (rc $rc)" [ "$rc" -eq 0 ]

B=$stage/usr/bin/trackaudit
mkdir -p "$tmp/elsewhere"
check "--version: VERSION's" [ "$(cd / && "$B" --version)" = "trackaudit $version" ]
(cd / && "$B" --help) >"$tmp/help"
has "$tmp/help" "under /usr/share/trackaudit"
# a bundled track from / (its profile CSV relative to the track), against the
# checkout's program on the same files: the same report but for the paths
for t in whistler-2010 whistler-2010-surveyed; do
  (cd / && "$B" audit --rules "$D/rules/containment.yaml" --format json "$D/tracks/$t.yaml") >"$tmp/inst.json" 2>"$tmp/err"
  rc=$?
  check "installed, from /: $t audited (rc $rc: $(head -2 "$tmp/err"))" [ "$rc" -le 1 ]
  "$BIN" audit --format json "tracks/$t.yaml" >"$tmp/checkout.json" 2>/dev/null
  sed "s|$D/||g" "$tmp/inst.json" >"$tmp/inst-rel.json"
  has "$tmp/inst.json" '"verdict": "FAIL"'
  check "installed $t: the checkout's report, paths aside" cmp -s "$tmp/inst-rel.json" "$tmp/checkout.json"
done
# the audit trail of the Markdown report names the version
(cd "$tmp/elsewhere" && "$B" audit --rules "$D/rules/containment.yaml" --format md -o w.md "$D/tracks/whistler-2010.yaml") \
  2>/dev/null
check "the audit trail shows version $version" grep -q "trackaudit $version" "$tmp/elsewhere/w.md"
# a user's file, from the user's directory
mkdir -p "$tmp/home"
cat >"$tmp/home/mytrack.yaml" <<'YAML'
name: my design
speeds: {design_max: 30.0, measured_max: 33.0}
turns:
  - name: T1
    sections:
      - {id: exit, turn_radius: 38.0, fillet_radius: 0.125, slope: 0.0, in_bend: true, exit_wall_height: 1.0}
YAML
(cd "$tmp/home" && TRACKAUDIT_DATA=$D "$B" audit mytrack.yaml --format json) >"$tmp/mine.json" 2>"$tmp/err"; rc=$?
check "installed: a user's track audited (rc $rc, a FAIL: $(head -2 "$tmp/err"))" [ "$rc" -eq 1 ]
has "$tmp/mine.json" "\"file\": \"$D/rules/containment.yaml\""
# no data on the search path: the error names it, exit 2, nothing written
(cd "$tmp/elsewhere" && "$B" audit "$tmp/home/mytrack.yaml") >"$tmp/out" 2>"$tmp/err"; rc=$?
check "DESTDIR install, no TRACKAUDIT_DATA: default rules not found, exit 2 (rc $rc)" [ "$rc" -eq 2 ]
has "$tmp/err" "searched relative to the working directory, then under /usr/share/trackaudit"
check "... nothing on stdout" [ ! -s "$tmp/out" ]

# a program against the installed library, through pkg-config
if need pkg-config pkg-config; then
  cat >"$tmp/paper.c" <<'C'
/* the paper's Results, gamma = 8 deg at 39.81 m/s: h_z = 1.04 m +- 0.01 */
#include <math.h>
#include <stdio.h>
#include <trackaudit.h>
int main(void)
{
    char msg[256];
    ta_sim_settings st;
    ta_sim_settings_defaults(&st);
    ta_sim *sim;
    if (ta_sim_create(&st, &sim, msg, sizeof msg) != TA_OK) {
        fprintf(stderr, "%s\n", msg);
        return 2;
    }
    ta_sim_input in;
    ta_sim_input_defaults(&in);
    ta_surface_torus(&in.surface, 38.0, 0.125);
    in.speed_mps = 39.81;
    in.entry_angle_rad = 8.0 * 3.14159265358979323846 / 180.0;
    ta_sim_result r;
    if (ta_sim_run(sim, &in, &r, 0.0, NULL, NULL) != TA_OK) return 3;
    printf("%.3f\n", r.zenith_height_m);
    ta_sim_free(sim);
    return fabs(r.zenith_height_m - 1.04) <= 0.01 ? 0 : 1;
}
C
  pc() { PKG_CONFIG_PATH=$stage/usr/lib/pkgconfig PKG_CONFIG_SYSROOT_DIR=$stage pkg-config "$@"; }
  check "pkg-config knows trackaudit $version" [ "$(pc --modversion trackaudit 2>&1)" = "$version" ]
  ${CC:-cc} -std=c11 -Wall -Wextra -Wpedantic -Werror $MAKE_LDFLAGS -o "$tmp/paper" "$tmp/paper.c" \
    $(pc --cflags --libs trackaudit) 2>"$tmp/cc.err"; rc=$?
  check "a program builds with pkg-config --cflags --libs trackaudit (rc $rc: $(head -3 "$tmp/cc.err"))" [ "$rc" -eq 0 ]
  hz=$("$tmp/paper"); rc=$?
  check "... and gives the paper's h_z 1.04 +- 0.01 m at 8 deg (got $hz)" [ "$rc" -eq 0 ]
  # each installed header on its own, as strict as the program
  for h in "$I"/*.h; do
    printf '#include <%s>\nint main(void) { return 0; }\n' "${h##*/}" >"$tmp/one.c"
    ${CC:-cc} -std=c11 -Wall -Wextra -Wpedantic -Werror -fsyntax-only "$tmp/one.c" $(pc --cflags trackaudit) \
      2>"$tmp/cc.err"; rc=$?
    check "<${h##*/}> compiles alone (rc $rc: $(head -2 "$tmp/cc.err"))" [ "$rc" -eq 0 ]
  done
fi
if need man man-db; then
  check "man finds the installed page" sh -c "MANPATH='$stage/usr/share/man' man -w trackaudit | grep -q '$stage'"
fi

inst uninstall DESTDIR="$stage" PREFIX=/usr >"$tmp/log" 2>&1; rc=$?
check "make uninstall (rc $rc)" [ "$rc" -eq 0 ]
left=$(cd "$stage" && find . -type f -o -type l | head -5)
check "uninstall leaves no file ($left)" [ -z "$left" ]
left=$(cd "$stage" && find . -name '*trackaudit*' | head -5)
check "uninstall leaves no trackaudit directory ($left)" [ -z "$left" ]

# ---------------------------------------------------------------- 2. PREFIX
prefix=$tmp/prefix
inst install PREFIX="$prefix" >"$tmp/log" 2>&1; rc=$?
check "make install PREFIX=$prefix (rc $rc)" [ "$rc" -eq 0 ]
B=$prefix/bin/trackaudit
P=$prefix/share/trackaudit
(cd / && "$B" audit "$P/tracks/whistler-2010-after.yaml" --format json) >"$tmp/a.json" 2>"$tmp/err"; rc=$?
check "from /, no options: the compiled-in default rules (rc $rc: $(head -2 "$tmp/err"))" [ "$rc" -eq 0 ]
has "$tmp/a.json" "\"file\": \"$P/rules/containment.yaml\""
# an installed rule set by its name (issue 27: only a full path worked)
(cd / && "$B" audit "$P/tracks/whistler-2010.yaml" --rules fibt-2007.yaml --format json) >"$tmp/h.json" \
  2>"$tmp/err"; rc=$?
check "from /, --rules fibt-2007.yaml: the installed rule set, Whistler passes (rc $rc: $(head -2 "$tmp/err"))" [ "$rc" -eq 0 ]
has "$tmp/h.json" "\"file\": \"$P/rules/fibt-2007.yaml\""
(cd / && "$B" rules) >"$tmp/out" 2>&1
check "trackaudit rules lists the installed homologation" grep -q "^homologation  *$P/rules/homologation.yaml\$" "$tmp/out"
# no track argument: the bundled tracks, reports into the working directory's
# reports/ (made when missing)
mkdir -p "$tmp/elsewhere" "$tmp/home/proj"
(cd "$tmp/elsewhere" && SOURCE_DATE_EPOCH=1704067200 "$B" audit --quiet) >"$tmp/out" 2>"$tmp/err"; rc=$?
check "no argument: every bundled track audited (rc $rc: $(head -2 "$tmp/err"))" [ "$rc" -eq 1 ]
check "... reports written to ./reports" [ -f "$tmp/elsewhere/reports/whistler-2010.html" ]
check "... one report set per bundled track" \
  [ "$(ls "$tmp/elsewhere/reports"/*.json | wc -l)" -eq "$(ls tracks/*.yaml | wc -l)" ]
# a user's project with its own tracks/: those, under the installed rules
mkdir -p "$tmp/home/proj/tracks"
cp "$tmp/home/mytrack.yaml" "$tmp/home/proj/tracks/"
(cd "$tmp/home/proj" && "$B" audit --quiet --format json) >"$tmp/out" 2>"$tmp/err"; rc=$?
check "a project's tracks/ under the installed rules (rc $rc)" [ "$rc" -eq 1 ]
has "$tmp/out" '"file": "tracks/mytrack.yaml"'
has "$tmp/out" "\"file\": \"$P/rules/containment.yaml\""
# TRACKAUDIT_DATA overrides the compiled-in directory, and is alone
mkdir -p "$tmp/data/rules"
cp rules/fibt-2007.yaml "$tmp/data/rules/containment.yaml"
(cd / && TRACKAUDIT_DATA=$tmp/data "$B" audit "$P/tracks/whistler-2010.yaml" --format json) >"$tmp/out" 2>"$tmp/err"
rc=$?
check "TRACKAUDIT_DATA's rules are used (FIBT 2007: Whistler as raced passes, rc $rc)" [ "$rc" -eq 0 ]
has "$tmp/out" "\"file\": \"$tmp/data/rules/containment.yaml\""
(cd / && TRACKAUDIT_DATA=$tmp/data "$B" audit) >"$tmp/out" 2>"$tmp/err"; rc=$?
check "TRACKAUDIT_DATA without tracks/: no fallback, exit 2 (rc $rc)" [ "$rc" -eq 2 ]
has "$tmp/err" "searched under TRACKAUDIT_DATA=$tmp/data only"
(cd / && TRACKAUDIT_DATA= "$B" audit "$P/tracks/whistler-2010-after.yaml") >/dev/null 2>&1; rc=$?
check "an empty TRACKAUDIT_DATA is unset (rc $rc)" [ "$rc" -eq 0 ]
# uninstall keeps what it did not install, and says so
echo "name: mine" >"$P/tracks/mine.yaml"
inst uninstall PREFIX="$prefix" >"$tmp/log" 2>&1; rc=$?
check "make uninstall PREFIX (rc $rc)" [ "$rc" -eq 0 ]
has "$tmp/log" "holds files trackaudit did not install: left in place"
left=$(cd "$prefix" && find . -type f | grep -v '^\./share/trackaudit/tracks/mine\.yaml$' | head -5)
check "uninstall removed every installed file, kept the user's ($left)" \
  [ -z "$left" ] && [ -f "$P/tracks/mine.yaml" ]
finish cli_install
