#!/bin/sh
# tools/sundials_o2.sh DIR - an -O2 build of the installed SUNDIALS version's
# CVODE and serial vector, from Debian's own source package (make deps).
#
# Debian 12's libsundials 6.4.1 is compiled without optimisation (its rules
# pass -DCMAKE_C_FLAGS=-fcommon, which replaces dpkg's -O2); CVODE's own code
# is about 40% of the audit's instructions.  This fetches the source package of
# exactly the installed libsundials-dev version with apt-get source (a private
# deb-src list under DIR: the system's apt configuration is not touched),
# builds CVODE and the serial vector as static libraries at -O2 with CMake
# into DIR/prefix, checks that a CVODE program built against them gives the
# known answer, and writes DIR/sundials.mk with SUNDIALS_CFLAGS and
# SUNDIALS_LIBS for the Makefile.  On any failure DIR/sundials.mk says why and
# sets nothing: the build uses the system library.  Always exits 0; the log is
# DIR/log.  SUNDIALS_O2_MIRROR replaces http://deb.debian.org/debian.  No copy of SUNDIALS enters the repository (DIR is under build/).
set -u
dir=${1:?usage: tools/sundials_o2.sh DIR}
mkdir -p "$dir" || exit 0
dir=$(cd "$dir" && pwd)
log=$dir/log
mk=$dir/sundials.mk
: >"$log"
give_up() {
    echo "tools/sundials_o2.sh: $1; using the system's SUNDIALS (see $log)" >&2
    printf '# tools/sundials_o2.sh: no -O2 SUNDIALS (%s): the system library is used\n' "$1" >"$mk"
    exit 0
}
run() { echo "+ $*" >>"$log"; "$@" >>"$log" 2>&1; }

command -v dpkg-query >/dev/null 2>&1 || give_up "not a Debian system"
ver=$(dpkg-query -W -f '${Version}' libsundials-dev 2>/dev/null) || give_up "libsundials-dev is not installed"
[ -n "$ver" ] || give_up "libsundials-dev is not installed"
codename=$(. /etc/os-release 2>/dev/null && echo "${VERSION_CODENAME:-}")
[ -n "$codename" ] || give_up "no VERSION_CODENAME in /etc/os-release"
if ! command -v cmake >/dev/null 2>&1; then
    [ "$(id -u)" = 0 ] || give_up "cmake is missing (apt-get install cmake, as root)"
    DEBIAN_FRONTEND=noninteractive run apt-get install -y -qq cmake || give_up "cannot install cmake"
fi
command -v "${CC:-cc}" >/dev/null 2>&1 || give_up "no C compiler"

# the source package, through a deb-src list of our own
apt_dir=$dir/apt
mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$dir/src"
mirror=${SUNDIALS_O2_MIRROR:-http://deb.debian.org/debian}
printf 'deb-src %s %s main\ndeb-src %s %s-updates main\n' "$mirror" "$codename" "$mirror" "$codename" \
    >"$apt_dir/sources.list"
APT="apt-get -q -o Dir::Etc::SourceList=$apt_dir/sources.list -o Dir::Etc::SourceParts=/nonexistent \
 -o Dir::State::Lists=$apt_dir/lists -o Dir::Cache=$apt_dir/cache -o Acquire::Retries=1 -o Acquire::http::Timeout=20"
# shellcheck disable=SC2086
run $APT update || give_up "apt-get update of the deb-src list failed"
rm -rf "$dir/src" && mkdir -p "$dir/src"
# shellcheck disable=SC2086
(cd "$dir/src" && run $APT source --download-only "sundials=$ver") || give_up "apt-get source sundials=$ver failed"
orig=$(ls "$dir/src"/sundials_*.orig.tar.* 2>/dev/null | head -n 1)
[ -n "$orig" ] || give_up "no orig tarball in the source package"
if command -v dpkg-source >/dev/null 2>&1; then
    (cd "$dir/src" && run dpkg-source -x ./*.dsc tree) || give_up "dpkg-source -x failed"
else # Debian's patches only touch CMake and tests; the C sources are the orig tarball's
    mkdir -p "$dir/src/tree" && run tar -xf "$orig" -C "$dir/src/tree" --strip-components=1 ||
        give_up "cannot unpack $orig"
fi

# CVODE and the serial vector, static, -O2 (the package's own -fcommon kept)
rm -rf "$dir/cmake" "$dir/prefix"
mkdir -p "$dir/cmake"
run cmake -S "$dir/src/tree" -B "$dir/cmake" -DCMAKE_INSTALL_PREFIX="$dir/prefix" -DCMAKE_INSTALL_LIBDIR=lib \
    -DCMAKE_BUILD_TYPE=None -DCMAKE_C_FLAGS="-O2 -fcommon" -DBUILD_SHARED_LIBS=OFF -DBUILD_STATIC_LIBS=ON \
    -DBUILD_CVODE=ON -DBUILD_ARKODE=OFF -DBUILD_CVODES=OFF -DBUILD_IDA=OFF -DBUILD_IDAS=OFF -DBUILD_KINSOL=OFF \
    -DEXAMPLES_ENABLE_C=OFF -DEXAMPLES_INSTALL=OFF -DSUNDIALS_INDEX_SIZE=64 || give_up "cmake configure failed"
run cmake --build "$dir/cmake" -j 2 || give_up "the build failed"
run cmake --install "$dir/cmake" || give_up "the install failed"
inc=$dir/prefix/include
libs="$dir/prefix/lib/libsundials_cvode.a $dir/prefix/lib/libsundials_nvecserial.a"
for f in $libs "$inc/cvode/cvode.h"; do [ -f "$f" ] || give_up "missing $f"; done

# the check: y' = -y, y(0) = 1, y(1) = exp(-1) to 1e-6
cat >"$dir/check.c" <<'EOF'
#include <math.h>
#include <stdio.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>
static int f(realtype t, N_Vector y, N_Vector yd, void *u) { (void)t; (void)u;
    NV_Ith_S(yd, 0) = -NV_Ith_S(y, 0); return 0; }
int main(void) {
    SUNContext ctx; if (SUNContext_Create(NULL, &ctx)) return 1;
    N_Vector y = N_VNew_Serial(1, ctx); NV_Ith_S(y, 0) = 1.0;
    void *cv = CVodeCreate(CV_ADAMS, ctx);
    SUNNonlinearSolver nls = SUNNonlinSol_FixedPoint(y, 0, ctx);
    if (!y || !cv || !nls || CVodeInit(cv, f, 0.0, y) || CVodeSStolerances(cv, 1e-10, 1e-12) ||
        CVodeSetNonlinearSolver(cv, nls)) return 1;
    realtype t; if (CVode(cv, 1.0, y, &t, CV_NORMAL) < 0) return 1;
    double e = fabs(NV_Ith_S(y, 0) - exp(-1.0));
    CVodeFree(&cv); SUNNonlinSolFree(nls); N_VDestroy(y); SUNContext_Free(&ctx);
    printf("%g\n", e); return e < 1e-6 ? 0 : 1; }
EOF
# shellcheck disable=SC2086
run "${CC:-cc}" -O2 -I"$inc" -o "$dir/check" "$dir/check.c" $libs -lm || give_up "the check program does not build"
run "$dir/check" || give_up "the check program gives the wrong answer"
rm -rf "$dir/src" "$dir/cmake" "$apt_dir" # 120 MB of source, objects and lists; the libraries and headers stay
{
    echo "# tools/sundials_o2.sh: SUNDIALS $ver (Debian's source package), CVODE and the serial vector at -O2"
    echo "SUNDIALS_O2_VERSION := $ver"
    echo "SUNDIALS_CFLAGS ?= -I$inc"
    echo "SUNDIALS_LIBS ?= $libs"
} >"$mk"
echo "tools/sundials_o2.sh: SUNDIALS $ver built at -O2 into $dir/prefix"
exit 0
