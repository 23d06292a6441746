#!/bin/sh
# Files and output: each check is the reproducer of a bug once found, and
# each failed before its fix.
#  - profile_file is resolved inside the track file's folder: an absolute
#    path, '..' or a symlink leading outside is refused unless
#    --allow-outside-profiles; '-' is not standard input; a FIFO or a device
#    is refused at once (no hang); a file that is not a .csv is never shown;
#  - -o and --reports-dir never replace a profile CSV (an input), however
#    spelt;
#  - -o a/link.md -> b/real.md puts the figures beside b/real.md;
#  - every temporary is fsync'd before the renames, the directory after (strace,
#    when it can trace here), and a failing fsync replaces nothing;
#  - speed, calibrate and the audit text escape names, files and ids, and cut
#    ids at character boundaries;
#  - one run reports a bad curve and the split and station errors behind it;
#    a CSV of 598 errors shows 200 and says "398 more errors not shown";
#  - an audit by hand of unchanged inputs rewrites nothing (the date is kept).
# Every wait is bounded (timeout), so the suite cannot hang.  Under strace,
# LeakSanitizer cannot run (it needs ptrace itself): detect_leaks=0 there.
. tests/cli_lib.sh
ROOT=$(pwd)
S=tracks/whistler-2010-surveyed.yaml
CSV=tracks/profiles/whistler-t16-exit.csv
E=$(printf '\033')
# a track in $tmp/t whose one profile_file is $1 (the surveyed Whistler's)
mkdir -p "$tmp/t/profiles" "$tmp/out"
cp $CSV "$tmp/t/profiles/"
with_profile() { sed "s|profile_file: .*|profile_file: \"$1\"|" $S >"$tmp/t/x.yaml"; }
printf 'SECRET-LINE-1,root:x:0\nSECRET-LINE-2\n' >"$tmp/out/secret.txt"
cp $CSV "$tmp/out/outside.csv"

# --- 1. profile_file paths ------------------------------------------------------
ln -s "$tmp/out/secret.txt" "$tmp/t/link.csv"
ln -s "../out" "$tmp/t/away"
mkfifo "$tmp/t/fifo.csv"; mkdir "$tmp/t/dir.csv"
for p in "$tmp/out/secret.txt" "../out/secret.txt" "profiles/../../out/outside.csv" "link.csv" \
         "away/outside.csv" "-" "fifo.csv" "dir.csv" "/dev/zero" "/dev/stdin"; do
  with_profile "$p"
  timeout 20 "$BIN" validate "$tmp/t/x.yaml" <"$tmp/out/outside.csv" >"$tmp/o" 2>"$tmp/err"; rc=$?
  check "profile_file '$p': refused with exit 2, at once (rc $rc)" [ "$rc" -eq 2 ]
  check "... a located error at the track's profile_file" \
    grep -q "x.yaml:28:23: error: /turns/0/sections/0/profile_file: " "$tmp/err"
  lacks "$tmp/err" "SECRET-LINE"
done
with_profile "-"; "$BIN" validate "$tmp/t/x.yaml" <"$tmp/out/outside.csv" 2>"$tmp/err"
has "$tmp/err" "'-' (standard input) is not read for a profile"
with_profile "fifo.csv"; timeout 20 "$BIN" validate "$tmp/t/x.yaml" 2>"$tmp/err"
has "$tmp/err" "is a FIFO (named pipe), not a regular file"
with_profile "link.csv"; "$BIN" validate "$tmp/t/x.yaml" 2>"$tmp/err"
has "$tmp/err" "leads outside the folder"
# the option allows other places, never a non-regular file nor a non-CSV's content
with_profile "$tmp/out/outside.csv"
check "--allow-outside-profiles: an absolute path to a CSV is read" \
  "$BIN" validate --allow-outside-profiles "$tmp/t/x.yaml" >/dev/null
with_profile "away/outside.csv"
check "--allow-outside-profiles: a link leading outside is read" \
  "$BIN" validate --allow-outside-profiles "$tmp/t/x.yaml" >/dev/null
for p in "$tmp/out/secret.txt" "link.csv"; do
  with_profile "$p"; "$BIN" validate --allow-outside-profiles "$tmp/t/x.yaml" >/dev/null 2>"$tmp/err"; rc=$?
  check "--allow-outside-profiles, '$p' (not a profile): exit 2 (rc $rc)" [ "$rc" -eq 2 ]
  lacks "$tmp/err" "SECRET-LINE"
done
has "$tmp/err" "the first line must be the header y_m,z_m"
for p in "fifo.csv" "/dev/zero" "-"; do
  with_profile "$p"; timeout 20 "$BIN" validate --allow-outside-profiles "$tmp/t/x.yaml" </dev/null >/dev/null 2>&1
  rc=$?; check "--allow-outside-profiles still refuses '$p' (rc $rc)" [ "$rc" -eq 2 ]
done
with_profile "$tmp/out/outside.csv"
timeout 120 "$BIN" audit "$tmp/t/x.yaml" >/dev/null 2>"$tmp/err"; rc=$?
check "audit refuses the absolute profile_file (rc $rc)" [ "$rc" -eq 2 ]
timeout 300 "$BIN" audit --allow-outside-profiles "$tmp/t/x.yaml" --format json -o "$tmp/o.json" 2>"$tmp/err"; rc=$?
check "audit --allow-outside-profiles audits it (rc $rc: $(head -c 300 "$tmp/err"))" [ "$rc" -le 1 ]
for c in audit speed calibrate validate; do
  "$BIN" $c --help >"$tmp/help" 2>&1
  has "$tmp/help" "--allow-outside-profiles"
done

# --- 2. no output replaces a profile CSV ------------------------------------------
mkdir -p "$tmp/g/profiles"; cp $S "$tmp/g/"; cp $CSV "$tmp/g/profiles/"
G=$tmp/g/whistler-2010-surveyed.yaml; GC=$tmp/g/profiles/whistler-t16-exit.csv
ln -s "$GC" "$tmp/g/csv-link.md"
for target in "$GC" "$tmp/g/profiles/../profiles/whistler-t16-exit.csv" "$tmp/g/csv-link.md"; do
  timeout 120 "$BIN" audit "$G" --format md -o "$target" >/dev/null 2>"$tmp/err"; rc=$?
  check "-o $target (a profile CSV) refused before the work, exit 2 (rc $rc)" [ "$rc" -eq 2 ]
  check "... says it is the input" grep -q "is the input $GC" "$tmp/err"
done
check "the profile CSV is intact" cmp -s $CSV "$GC"
# --reports-dir: a profile named like a report (the surveyed track's profile is NAME.md)
mkdir -p "$tmp/rd/tracks" "$tmp/rd/reports"; cp -r rules "$tmp/rd/"
cp $CSV "$tmp/rd/tracks/w.md"
sed 's|profile_file: .*|profile_file: w.md|' $S >"$tmp/rd/tracks/w.yaml"
(cd "$tmp/rd" && timeout 120 "$BIN" audit --quiet --reports-dir tracks >/dev/null 2>"$tmp/err"); rc=$?
check "--reports-dir over a profile CSV refused, exit 2 (rc $rc)" [ "$rc" -eq 2 ]
check "... the profile CSV is intact" cmp -s $CSV "$tmp/rd/tracks/w.md"
check "... and nothing else was written" [ "$(ls "$tmp/rd/tracks" | tr '\n' ' ')" = "w.md w.yaml " ]

# --- 3. -o through a symlink: the figures go beside the real file -------------------
mkdir -p "$tmp/a" "$tmp/b"; echo old >"$tmp/b/real.md"; ln -s ../b/real.md "$tmp/a/link.md"
timeout 120 "$BIN" audit tracks/whistler-2010.yaml --format md -o "$tmp/a/link.md" >/dev/null 2>"$tmp/err"; rc=$?
check "-o a/link.md -> b/real.md: written (rc $rc)" [ "$rc" -le 1 ]
check "... a/ holds only the link" [ "$(ls "$tmp/a")" = "link.md" ]
n=0; missing=0
for f in $(grep -o '([^()]*\.svg)' "$tmp/b/real.md" | tr -d '()'); do
  n=$((n + 1)); [ -f "$tmp/b/$f" ] || missing=$((missing + 1))
done
check "... every figure link of b/real.md ($n) is a file in b/ ($missing missing)" [ "$n" -gt 0 -a "$missing" -eq 0 ]

# --- 4. fsync before the renames, the directory after -------------------------------
if need strace strace && can "strace cannot trace here (ptrace refused?)" strace -f -o /dev/null true; then
  mkdir -p "$tmp/fs"; echo old >"$tmp/fs/r.md"
  ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 strace -f -y -e trace=fsync,rename -o "$tmp/trace" \
    timeout 120 "$BIN" audit tracks/whistler-2010.yaml --format md -o "$tmp/fs/r.md" >/dev/null 2>&1
  # every rename's temporary was fsync'd before the first rename; the directory after the last
  sum=$(awk -v dir="$tmp/fs" '
    /fsync\(/ { if (match($0, /<[^>]*>/)) { p = substr($0, RSTART + 1, RLENGTH - 2);
                if (renames == 0) synced[p] = 1; else if (p == dir) dirsync = 1 } }
    /rename\(/ { split($0, q, "\""); renames++; if (!(q[2] in synced)) bad++ }
    END { printf "%d renames, %d of them unsynced, directory synced after: %d", renames, bad, dirsync;
          exit !(renames >= 2 && bad == 0 && dirsync) }' "$tmp/trace"); rc=$?
  check "every temporary fsync'd before the renames, the directory after ($sum)" [ "$rc" -eq 0 ]
  # a failing fsync (EIO on the third): exit 2, nothing replaced, no temporary left
  echo old >"$tmp/fs/r.md"
  ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0 strace -f -o /dev/null -e trace=fsync -e inject=fsync:error=EIO:when=3 \
    timeout 120 "$BIN" audit tracks/whistler-2010.yaml --format md -o "$tmp/fs/r.md" >/dev/null 2>"$tmp/err"; rc=$?
  check "fsync failing: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
  has "$tmp/err" "Input/output error"
  check "... r.md is the old one" [ "$(cat "$tmp/fs/r.md")" = "old" ]
  check "... no temporary left" [ -z "$(ls "$tmp/fs" | grep '\.tmp\.')" ]
fi

# --- 5. terminal safety ----------------------------------------------------------------
f="$tmp/ev${E}il.yaml"
sed -e 's/^name: .*/name: "Evil\\e[31mRED"/' \
    -e 's/id: t1-entry-inside/id: "\\e[2Jzz-ééééééééééééééééééééééééééé"/' tracks/example-design.yaml >"$f"
for c in speed calibrate audit; do
  timeout 300 "$BIN" $c "$f" >"$tmp/$c.out" 2>"$tmp/$c.err"; rc=$?
  check "$c on a track with escapes in its name, id and file name runs (rc $rc)" [ "$rc" -le 1 ]
  check "... $c prints no escape byte" [ "$(grep -c "$E" "$tmp/$c.out")" -eq 0 ]
  check "... $c output is valid UTF-8" iconv -f UTF-8 -t UTF-8 "$tmp/$c.out" -o /dev/null
done
cp $CSV "$tmp/ev${E}il.csv"
"$BIN" fit-profile "$tmp/ev${E}il.csv" >"$tmp/fit.out"
check "fit-profile prints no escape byte from the file name" [ "$(grep -c "$E" "$tmp/fit.out")" -eq 0 ]
mkdir -p "$tmp/e/tracks" "$tmp/e/r${E}d"; cp -r rules "$tmp/e/"; cp tracks/whistler-2010.yaml "$tmp/e/tracks/"
(cd "$tmp/e" && timeout 120 "$BIN" audit --reports-dir "r${E}d" >"$tmp/sum.out" 2>&1)
check "the audit summary prints no escape byte from --reports-dir" [ "$(grep -c "$E" "$tmp/sum.out")" -eq 0 ]
has "$tmp/sum.out" 'reports written to r\ed/'
has "$tmp/speed.out" 'track: Evil\e[31mRED ('
has "$tmp/calibrate.out" 'track: Evil\e[31mRED ('
has "$tmp/speed.out" '\e[2Jzz-'
has "$tmp/audit.out" '| \e[2Jzz-ééééééééééééééééééééééééééé | 80.0 |'

# --- 6. diagnostics --------------------------------------------------------------------
sed -e 's/radius: 30.0, direction/radius: -5, direction/' -e 's/station: 1270.0, time/station: 99999.0, time/' \
    -e 's/station: 80.0 /station: 88888.0 /' tracks/example-design.yaml >"$tmp/bc.yaml"
"$BIN" validate "$tmp/bc.yaml" 2>"$tmp/err"
has "$tmp/err" "/centreline/curves/13/radius: must be within"
has "$tmp/err" "/timing/7/station: must be inside the centreline"
has "$tmp/err" "/turns/0/sections/0/station: must be inside the centreline"
{ echo y_m,z_m; i=0; while [ $i -lt 598 ]; do echo nan,0; i=$((i + 1)); done; } >"$tmp/t/many.csv"
with_profile many.csv; "$BIN" validate "$tmp/t/x.yaml" 2>"$tmp/err"
n=$(grep -c 'many.csv:[0-9]*:1: error: point' "$tmp/err")
check "598 errors: 200 shown (got $n)" [ "$n" -eq 200 ]
has "$tmp/err" "many.csv: error: 398 more errors not shown"
check "... and no other count" [ "$(grep -c 'more errors not shown' "$tmp/err")" -eq 1 ]
check "... the track's line comes first ('errors follow')" sh -c "head -n 1 '$tmp/err' | grep -q 'errors follow'"

# --- 7. the reports' date: a run by hand of unchanged inputs rewrites nothing ----------
mkdir -p "$tmp/d/reports"; cp -r tracks rules "$tmp/d/"
(cd "$tmp/d" && SOURCE_DATE_EPOCH=1704067200 timeout 300 "$BIN" audit --quiet >/dev/null 2>&1)
cp -r "$tmp/d/reports" "$tmp/d/before"
(cd "$tmp/d" && unset SOURCE_DATE_EPOCH && timeout 300 "$BIN" audit --quiet >/dev/null 2>"$tmp/err"); rc=$?
check "audit by hand (no SOURCE_DATE_EPOCH) runs (rc $rc)" [ "$rc" -le 1 ]
check "... and rewrites nothing: the reports keep their date" diff -r "$tmp/d/before" "$tmp/d/reports"
sed -i 's/exit_wall_height: 1.0 .*/exit_wall_height: 1.2/' "$tmp/d/tracks/whistler-2010.yaml"
(cd "$tmp/d" && unset SOURCE_DATE_EPOCH && timeout 300 "$BIN" audit --quiet >/dev/null 2>&1)
lacks "$tmp/d/reports/whistler-2010.md" "| date (UTC) | 2024-01-01T00:00:00Z |"
has "$tmp/d/reports/example-design.md" "| date (UTC) | 2024-01-01T00:00:00Z |"
(cd "$tmp/d" && SOURCE_DATE_EPOCH=1704153600 timeout 300 "$BIN" audit --quiet >/dev/null 2>&1)
has "$tmp/d/reports/example-design.md" "| date (UTC) | 2024-01-02T00:00:00Z |"
# a FIFO in place of a report: written directly (output_file.h), and the date check never blocks on it
rm "$tmp/d/reports/whistler-2010.md"; mkfifo "$tmp/d/reports/whistler-2010.md"
(timeout 120 cat "$tmp/d/reports/whistler-2010.md" >"$tmp/from-fifo.md") & reader=$!
(cd "$tmp/d" && unset SOURCE_DATE_EPOCH && timeout 120 "$BIN" audit --quiet >/dev/null 2>&1); rc=$?
wait $reader
check "a FIFO as reports/NAME.md: the audit completes (rc $rc) and writes the report into it" \
  [ "$rc" -le 1 -a -s "$tmp/from-fifo.md" ]

# tools/reports_epoch.sh sees a profile CSV as an input: edited, no date (make's date is not stale)
if git --version >/dev/null 2>&1; then
  mkdir -p "$tmp/git"; cp -r tools tracks rules "$tmp/git/"
  (cd "$tmp/git" && git init -q && git add -A && git -c user.name=t -c user.email=t@t commit -qm t) >/dev/null 2>&1
  e1=$(cd "$tmp/git" && sh tools/reports_epoch.sh)
  echo "# edited" >>"$tmp/git/$CSV"
  e2=$(cd "$tmp/git" && sh tools/reports_epoch.sh)
  check "reports_epoch.sh: committed inputs give a date ($e1), an edited profile CSV none ('$e2')" \
    [ -n "$e1" -a -z "$e2" ]
fi

finish cli_files
