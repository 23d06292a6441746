#!/bin/sh
# What a new user meets first (issue 27, item 7), each against what it must say:
#   - --rules NAME finds a rule set on the data search path by name (with or
#     without .yaml) from any directory; `trackaudit rules` lists them; an
#     unknown name is exit 2 naming it;
#   - the default reports directory is made when missing; when it cannot be,
#     the error names it as the default;
#   - a number without a unit says so in the help (--friction MU (dimensionless));
#   - a section slope over 1 rad asks "percent? slopes are in rad", located;
#   - no input found on the data path (a track of tracks/, the default or a
#     named rule set) is opened unless it is a regular file: a FIFO there is
#     refused at once (never a hang), and a device named on the command line too;
#   - no error shows the bytes of a file that is not YAML (a track symlinked
#     to /etc/passwd).
. tests/cli_lib.sh
ROOT=$(pwd)
W=tracks/whistler-2010.yaml

# --- rule sets by name -----------------------------------------------------------
mkdir -p "$tmp/elsewhere"
for name in containment containment.yaml; do
  (cd "$tmp/elsewhere" && TRACKAUDIT_DATA=$ROOT "$BIN" audit "$ROOT/$W" --rules "$name" --format json) \
    >"$tmp/r.json" 2>"$tmp/err"; rc=$?
  check "--rules $name from another directory: audited, Turn 16 fails (rc $rc: $(head -c 200 "$tmp/err"))" [ "$rc" -eq 1 ]
  has "$tmp/r.json" "\"file\": \"$ROOT/rules/containment.yaml\""
done
(cd "$tmp/elsewhere" && TRACKAUDIT_DATA=$ROOT "$BIN" audit "$ROOT/$W" --rules nosuch) >"$tmp/out" 2>"$tmp/err"; rc=$?
check "--rules nosuch: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
has "$tmp/err" "nosuch"
check "... nothing on stdout" [ ! -s "$tmp/out" ]
(cd "$tmp/elsewhere" && TRACKAUDIT_DATA=$ROOT "$BIN" rules) >"$tmp/rules.txt" 2>&1; rc=$?
check "trackaudit rules: exit 0 (rc $rc)" [ "$rc" -eq 0 ]
for r in rules/*.yaml; do
  n=$(basename "$r" .yaml)
  check "... lists $n with its file" grep -q "^$n  *$ROOT/rules/$n.yaml\$" "$tmp/rules.txt"
done
check "... one line per rule set" [ "$(wc -l <"$tmp/rules.txt")" -eq "$(ls rules/*.yaml | wc -l)" ]
# the files in one column, two spaces past the longest name (homologation-point-mass is 23 long)
check "... the files aligned in one column" [ "$(awk '{ print index($0, "/") }' "$tmp/rules.txt" | sort -u | wc -l)" -eq 1 ]
mkdir -p "$tmp/empty"
TRACKAUDIT_DATA=$tmp/empty "$BIN" rules >"$tmp/out" 2>"$tmp/err"; rc=$?
check "trackaudit rules with no rules/: exit 2 naming the search path (rc $rc)" [ "$rc" -eq 2 ]
has "$tmp/err" "TRACKAUDIT_DATA=$tmp/empty"
"$BIN" --help | grep -q "^  rules " && ok || ko "--help lists the rules command"

# --- the reports directory --------------------------------------------------------
D=$tmp/data; mkdir -p "$D/tracks" "$D/rules" "$tmp/fresh"
cp "$W" "$D/tracks/"; cp rules/containment.yaml "$D/rules/"
(cd "$tmp/fresh" && TRACKAUDIT_DATA=$D "$BIN" audit --quiet) >"$tmp/out" 2>"$tmp/err"; rc=$?
check "audit in a fresh directory: reports/ made, exit 1 (rc $rc: $(head -c 200 "$tmp/err"))" [ "$rc" -eq 1 ]
check "... reports/whistler-2010.html written" [ -s "$tmp/fresh/reports/whistler-2010.html" ]
rm -rf "$tmp/fresh/reports"; : >"$tmp/fresh/reports"
(cd "$tmp/fresh" && TRACKAUDIT_DATA=$D "$BIN" audit --quiet) >"$tmp/out" 2>"$tmp/err"; rc=$?
check "reports is a file: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
has "$tmp/err" "the reports directory (the default, reports/; --reports-dir DIR to choose another)"
check "... nothing on stdout" [ ! -s "$tmp/out" ]
"$BIN" audit --quiet --reports-dir "$tmp/no/such" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "--reports-dir under a missing parent: exit 2 naming the option (rc $rc)" [ "$rc" -eq 2 ]
has "$tmp/err" "--reports-dir $tmp/no/such: cannot create it"

# --- units in the help ------------------------------------------------------------
for c in simulate speed ride; do
  "$BIN" $c --help >"$tmp/help"
  has "$tmp/help" "--friction MU (dimensionless)"
done

# --- a slope in percent -----------------------------------------------------------
sed 's/slope: 0.0 /slope: 12 /' "$W" >"$tmp/pct.yaml"
check "the test track has a slope to change" grep -q 'slope: 12 ' "$tmp/pct.yaml"
line=$(grep -n 'slope: 12 ' "$tmp/pct.yaml" | cut -d: -f1)
"$BIN" validate "$tmp/pct.yaml" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "slope: 12: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
check "... located, and asks whether it is a percentage ($(cat "$tmp/err"))" \
  grep -q "^$tmp/pct.yaml:$line:[0-9]*: error: /turns/0/sections/0/slope: must be within \[-0.35, 0.35\] rad (got 12): percent? slopes are in rad" "$tmp/err"
sed 's/slope: 0.0 /slope: 0.5 /' "$W" >"$tmp/half.yaml"
"$BIN" validate "$tmp/half.yaml" >/dev/null 2>"$tmp/err"
check "slope 0.5 rad: out of range, not asked about percent" sh -c "grep -q 'got 0.5' '$tmp/err' && ! grep -q percent '$tmp/err'"

# --- nothing but regular files from the data path, never a hang -------------------
F=$tmp/fifo; mkdir -p "$F/tracks" "$F/rules"
cp "$W" "$F/tracks/"; cp rules/containment.yaml "$F/rules/"; mkfifo "$F/tracks/zz.yaml"
(cd "$tmp/fresh" && rm -f reports && TRACKAUDIT_DATA=$F timeout 20 "$BIN" audit --quiet) >"$tmp/out" 2>"$tmp/err"; rc=$?
check "a FIFO in tracks/: exit 2, at once (rc $rc; 124 is a hang)" [ "$rc" -eq 2 ]
has "$tmp/err" "$F/tracks/zz.yaml: error: $F/tracks/zz.yaml is a FIFO (named pipe), not a regular file"
check "... no report written" [ ! -e "$tmp/fresh/reports/whistler-2010.html" ]
rm "$F/tracks/zz.yaml"; mv "$F/rules/containment.yaml" "$F/rules/real.yaml"; mkfifo "$F/rules/containment.yaml"
TRACKAUDIT_DATA=$F timeout 20 "$BIN" audit "$W" >"$tmp/out" 2>"$tmp/err"; rc=$?
check "the default rules a FIFO: exit 2, at once (rc $rc)" [ "$rc" -eq 2 ]
has "$tmp/err" "is a FIFO (named pipe), not a regular file"
TRACKAUDIT_DATA=$F timeout 20 "$BIN" audit "$W" --rules containment >"$tmp/out" 2>"$tmp/err"; rc=$?
check "--rules NAME a FIFO: exit 2, at once (rc $rc)" [ "$rc" -eq 2 ]
for dev in /dev/zero /dev/null /dev/tty; do
  [ -e "$dev" ] || continue
  timeout 20 "$BIN" audit "$dev" >"$tmp/out" 2>"$tmp/err"; rc=$?
  check "a device as the track ($dev): exit 2 unread (rc $rc)" [ "$rc" -eq 2 ]
  has "$tmp/err" "is a character device, not a regular file or a pipe: nothing was read from it"
done

# --- no bytes of a file that is not YAML -------------------------------------------
P=$tmp/passwd; mkdir -p "$P/tracks" "$P/rules"; cp rules/containment.yaml "$P/rules/"
printf 'root:x:0:0:root:/root:/bin/bash\nsecret-user:x:1000:1000::/home/s:/bin/sh\n' >"$tmp/shadowish"
ln -s "$tmp/shadowish" "$P/tracks/t.yaml"
(cd "$tmp/fresh" && TRACKAUDIT_DATA=$P "$BIN" audit --quiet) >"$tmp/out" 2>"$tmp/err"; rc=$?
check "a track that is a password file: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
has "$tmp/err" "the top level must be a mapping of keys to values (got text of"
for secret in root:x secret-user /bin/bash; do
  check "... the error does not show '$secret'" sh -c "! grep -qF -- '$secret' '$tmp/err' && ! grep -qF -- '$secret' '$tmp/out'"
done
"$BIN" validate "$tmp/shadowish" >"$tmp/out" 2>"$tmp/err"
check "validate of it: nothing of its bytes either" sh -c "! grep -qF 'root:x' '$tmp/err' && ! grep -qF 'root:x' '$tmp/out'"

finish cli_newuser
