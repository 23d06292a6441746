#!/bin/sh
# Nothing lost, nothing half-written, nothing read twice: each check is the
# reproducer of a way output was once lost or an input read twice.
#  - -o never replaces an input (however spelt) nor a device, FIFO or link;
#    modes follow the umask or the replaced file; a bad -o fails before the work;
#  - a report set is all or nothing; a signal leaves no temporary; two runs on
#    one directory do not interleave (the second waits); stale figures go;
#    figure names are unique across tracks;
#  - inputs are read once: pipes, FIFOs, '-' work and the trail hashes what
#    was parsed; validate checks type and size first and reads the document
#    to tell rules from tracks;
#  - every write is checked (/dev/full, a closed stdout, EPIPE: message, exit 2);
#  - text output escapes control characters and cuts at character boundaries.
# Every wait is bounded (timeout), so the suite cannot hang.
. tests/cli_lib.sh
ROOT=$(pwd)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$tmp"' EXIT
W=tracks/whistler-2010.yaml
# a fresh project layout (tracks/, rules/) in $1
layout() { mkdir -p "$1/reports" && cp -r "$ROOT/tracks" "$ROOT/rules" "$1/"; }

# --- 1. -o never replaces an input ---------------------------------------------
cp $W "$tmp/x.yaml"; cp rules/containment.yaml "$tmp/R.yaml"
ln -s "$tmp/x.yaml" "$tmp/link.yaml"; ln "$tmp/x.yaml" "$tmp/hard.yaml"
for target in "$tmp/x.yaml" "$tmp/link.yaml" "$tmp/hard.yaml" "$tmp/../$(basename "$tmp")/x.yaml"; do
  "$BIN" audit "$tmp/x.yaml" -o "$target" >/dev/null 2>"$tmp/err"; rc=$?
  check "-o $target (the input) refused, exit 2 (rc $rc)" [ "$rc" -eq 2 ]
  check "... says it is the input" grep -q 'is the input' "$tmp/err"
done
check "the input is intact" cmp -s $W "$tmp/x.yaml"
check "the link is still a link" [ -L "$tmp/link.yaml" ]
"$BIN" audit $W --rules "$tmp/R.yaml" -o "$tmp/R.yaml" >/dev/null 2>&1; rc=$?
check "--rules R -o R refused (rc $rc)" [ "$rc" -eq 2 ]
check "the rules are intact" cmp -s rules/containment.yaml "$tmp/R.yaml"
(cd "$tmp" && "$BIN" audit x.yaml --rules "$ROOT/rules/containment.yaml" -o ./x.yaml >/dev/null 2>&1); rc=$?
check "relative spelling refused (rc $rc)" [ "$rc" -eq 2 ]

# --- 1. non-regular targets are written, never replaced ------------------------------
"$BIN" audit $W -o /dev/full >/dev/null 2>"$tmp/err"; rc=$?
check "-o /dev/full: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
check "-o /dev/full: says why" grep -q 'No space left on device' "$tmp/err"
check "/dev/full is still a character device" [ -c /dev/full ]
ln -s /proc/self/fd/1 "$tmp/fd1"
"$BIN" audit $W --format json -o "$tmp/fd1" >"$tmp/via-link.json" 2>/dev/null
check "-o LINK-TO-/proc/self/fd/1 writes to stdout" grep -q '"verdict"' "$tmp/via-link.json"
check "... and the link stays a link" [ -L "$tmp/fd1" ]
"$BIN" audit $W --format json -o /dev/stdout >"$tmp/so.json" 2>/dev/null
check "-o /dev/stdout writes to stdout" grep -q '"verdict"' "$tmp/so.json"
echo first >"$tmp/append.json"
"$BIN" audit $W --format json -o /dev/stdout >>"$tmp/append.json" 2>/dev/null
check "-o /dev/stdout with >> keeps what was there" [ "$(head -n 1 "$tmp/append.json")" = first ]
check "... and appends the report" grep -q '"verdict"' "$tmp/append.json"
ls "$tmp" | grep -q '\.tmp\.' && ko "no temporaries beside the targets" || ok
mkfifo "$tmp/fifo"
(timeout 20 cat "$tmp/fifo" >"$tmp/from-fifo.json") & reader=$!
timeout 20 "$BIN" audit $W --format json -o "$tmp/fifo" >/dev/null 2>&1
wait $reader
check "-o FIFO is written to" grep -q '"verdict"' "$tmp/from-fifo.json"
check "... and stays a FIFO" [ -p "$tmp/fifo" ]
"$BIN" audit $W --format md -o /dev/stdout >/dev/null 2>"$tmp/err"; rc=$?
check "-o /dev/stdout for Markdown (figures beside it) refused (rc $rc)" [ "$rc" -eq 2 ]
ln -s "$tmp/real.json" "$tmp/out-link.json"; echo old >"$tmp/real.json"
"$BIN" audit $W --format json -o "$tmp/out-link.json" >/dev/null 2>&1
check "-o SYMLINK replaces the target" grep -q '"verdict"' "$tmp/real.json"
check "... not the link" [ -L "$tmp/out-link.json" ]

# --- 1. modes ------------------------------------------------------------------------
(umask 022; "$BIN" audit $W --format json -o "$tmp/m644.json" >/dev/null 2>&1)
(umask 077; "$BIN" audit $W --format json -o "$tmp/m600.json" >/dev/null 2>&1)
check "new file 0666 & ~022 = 644 ($(stat -c %a "$tmp/m644.json"))" [ "$(stat -c %a "$tmp/m644.json")" = 644 ]
check "new file 0666 & ~077 = 600 ($(stat -c %a "$tmp/m600.json"))" [ "$(stat -c %a "$tmp/m600.json")" = 600 ]
chmod 640 "$tmp/m644.json"
(umask 022; "$BIN" audit $W --format json -o "$tmp/m644.json" >/dev/null 2>&1)
check "a replaced file keeps its mode 640 ($(stat -c %a "$tmp/m644.json"))" [ "$(stat -c %a "$tmp/m644.json")" = 640 ]

# --- 1. a bad -o fails before the work -------------------------------------------------
# a track whose audit would fail numerically is not even audited: the check comes first
"$BIN" audit tracks/example-design.yaml -o /nonexistent-dir/r.txt >"$tmp/out" 2>"$tmp/err"; rc=$?
check "bad -o directory: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
check "... one line, before any progress" [ "$(wc -l <"$tmp/err")" -eq 1 ]
"$BIN" audit tracks/example-design.yaml -o "$tmp" >/dev/null 2>"$tmp/err"; rc=$?
check "-o DIRECTORY: exit 2 (rc $rc)" [ "$rc" -eq 2 ]

# --- 2. a report set is all or nothing --------------------------------------------
layout "$tmp/p1"
(cd "$tmp/p1" && SOURCE_DATE_EPOCH=1 "$BIN" audit --quiet >/dev/null 2>&1)
rm "$tmp/p1/reports/whistler-2010-after.json"; mkdir -p "$tmp/p1/reports/whistler-2010-after.json/x"
echo OLD >"$tmp/p1/reports/whistler-2010.json"
cp -a "$tmp/p1/reports" "$tmp/p1/before"
(cd "$tmp/p1" && SOURCE_DATE_EPOCH=2 "$BIN" audit --quiet >/dev/null 2>"$tmp/err"); rc=$?
check "a file that cannot be written: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
check "... and the directory is exactly as it was" diff -r "$tmp/p1/reports" "$tmp/p1/before"

# out of memory naming a figure of the set (the reproducer: the set was
# committed without that figure, exit 1): exit 3, the message, nothing
# written.  tests/fail_malloc.c, preloaded, fails every allocation of the size
# of "out/" + that figure's name + NUL.  Not under a sanitizer (its allocator
# must come first); the plain build runs it in every make check.
if nm -u "$BIN" 2>/dev/null | grep -q '__asan_init'; then
  echo "cli_output: the failing-malloc reproducer runs on the plain build only (this one is sanitized)"
elif need cc gcc && cc -shared -fPIC -o "$tmp/fail_malloc.so" tests/fail_malloc.c -ldl 2>"$tmp/cc.err"; then
  mkdir -p "$tmp/oom/tracks" && cp -r rules "$tmp/oom/" && cp $W "$tmp/oom/tracks/"
  name=whistler-2010-1-exit_inside-force.svg
  (cd "$tmp/oom" && TA_FAIL_MALLOC_SIZE=$((4 + ${#name} + 1)) LD_PRELOAD="$tmp/fail_malloc.so" \
    "$BIN" audit --quiet --reports-dir out >/dev/null 2>"$tmp/err"); rc=$?
  check "out of memory naming a figure: exit 3 (rc $rc)" [ "$rc" -eq 3 ]
  check "... says so" grep -q 'out of memory naming a figure' "$tmp/err"
  check "... nothing written" [ -z "$(ls -A "$tmp/oom/out" | grep -v '^\.trackaudit\.lock$')" ]
else
  ko "tests/fail_malloc.c does not build: $(head -3 "$tmp/cc.err")"
fi

# stale figures: a renamed section's SVGs go with its track's reports
layout "$tmp/p2"
(cd "$tmp/p2" && "$BIN" audit --quiet >/dev/null 2>&1)
n_old=$(ls "$tmp/p2/reports" | grep -c '^whistler-2010-1-exit_inside-')
sed -i 's/id: exit-inside/id: renamed-exit/' "$tmp/p2/tracks/whistler-2010.yaml"
(cd "$tmp/p2" && "$BIN" audit --quiet >/dev/null 2>&1)
check "figures of the old section were there ($n_old)" [ "$n_old" -eq 4 ]
check "stale figures removed" [ "$(ls "$tmp/p2/reports" | grep -c '^whistler-2010-1-exit_inside-')" -eq 0 ]
check "new figures written" [ "$(ls "$tmp/p2/reports" | grep -c '^whistler-2010-1-renamed_exit-')" -eq 4 ]
check "other tracks' figures kept" [ "$(ls "$tmp/p2/reports" | grep -c '^example-design-')" -ge 24 ]
check "lock file hidden in the directory" [ -f "$tmp/p2/reports/.trackaudit.lock" ]

# figure names unique across tracks: a.yaml section b-1-c vs a-1-b.yaml section c
mkdir -p "$tmp/p3/tracks" "$tmp/p3/reports"; cp -r rules "$tmp/p3/"
sed 's/id: exit-inside/id: b-1-c/' $W >"$tmp/p3/tracks/a.yaml"
sed 's/id: exit-inside/id: c/' $W >"$tmp/p3/tracks/a-1-b.yaml"
(cd "$tmp/p3" && "$BIN" audit --quiet >/dev/null 2>&1)
check "8 distinct figures for two tracks" [ "$(ls "$tmp/p3/reports" | grep -c '\.svg$')" -eq 8 ]
la=$(grep -o '([^)]*zenith\.svg)' "$tmp/p3/reports/a.md"); lb=$(grep -o '([^)]*zenith\.svg)' "$tmp/p3/reports/a-1-b.md")
check "the two reports link different figures ($la vs $lb)" [ "$la" != "$lb" ]
(cd "$tmp/p3" && "$BIN" audit --quiet >/dev/null 2>&1)
check "a second run keeps both tracks' figures" [ "$(ls "$tmp/p3/reports" | grep -c '\.svg$')" -eq 8 ]

# --- 2. signals leave no temporaries ---------------------------------------------
# Many tracks, so that the write phase lasts; the signal is sent as soon as a
# temporary exists (polled), and again at fixed delays.
layout "$tmp/p4"
i=0; while [ $i -lt 24 ]; do cp "$tmp/p4/tracks/whistler-2010.yaml" "$tmp/p4/tracks/w$i.yaml"; i=$((i + 1)); done
for sig in INT TERM HUP; do
  (cd "$tmp/p4" && exec "$BIN" audit --quiet >/dev/null 2>&1) & pid=$!
  n=0
  while [ $n -lt 20000 ] && ! ls "$tmp/p4/reports" | grep -q '\.tmp\.'; do
    kill -0 $pid 2>/dev/null || break; n=$((n + 1))
  done
  kill -$sig $pid 2>/dev/null; wait $pid 2>/dev/null
  left=$(ls -a "$tmp/p4/reports" | grep -c '\.tmp\.')
  check "SIG$sig during the run leaves no *.tmp.* ($left)" [ "$left" -eq 0 ]
done
for delay in 0.1 0.6; do
  (cd "$tmp/p4" && exec "$BIN" audit --quiet >/dev/null 2>&1) & pid=$!
  sleep $delay; kill -INT $pid 2>/dev/null; wait $pid 2>/dev/null
  left=$(ls -a "$tmp/p4/reports" | grep -c '\.tmp\.')
  check "SIGINT after ${delay}s leaves no *.tmp.* ($left)" [ "$left" -eq 0 ]
done

# --- 2. two runs on one directory do not interleave: the second waits -------------
layout "$tmp/p5"
(cd "$tmp/p5" && SOURCE_DATE_EPOCH=100 exec "$BIN" audit --quiet >/dev/null 2>"$tmp/a.err") & a=$!
n=0   # until A holds the lock
while [ $n -lt 200 ] && { [ ! -f "$tmp/p5/reports/.trackaudit.lock" ] || flock -n "$tmp/p5/reports/.trackaudit.lock" true; }; do
  sleep 0.05; n=$((n + 1))
done
kill -STOP $a
(cd "$tmp/p5" && SOURCE_DATE_EPOCH=200 exec timeout 120 "$BIN" audit --quiet >/dev/null 2>"$tmp/b.err") & b=$!
n=0   # until B says it waits (bounded: 20 s)
while [ $n -lt 400 ] && ! grep -q 'waiting for another run' "$tmp/b.err" 2>/dev/null; do sleep 0.05; n=$((n + 1)); done
sleep 0.5
check "B waits while A holds the directory" kill -0 $b
check "B says it is waiting" grep -q 'waiting for another run' "$tmp/b.err"
kill -CONT $a; wait $a; wait $b; rc=$?
check "B finishes after A (rc $rc)" [ "$rc" -le 1 ]
check "every report is B's, none A's" sh -c "! grep -l '1970-01-01T00:01:40Z' '$tmp'/p5/reports/*.html '$tmp'/p5/reports/*.md"
check "B's reports complete" [ "$(grep -l '1970-01-01T00:03:20Z' "$tmp"/p5/reports/*.md | wc -l)" -eq "$(ls "$ROOT"/tracks/*.yaml | wc -l)" ]

# --- 3. read once; '-' and pipes ---------------------------------------------------
sum=$(sha256sum <$W | cut -c1-64)
cat $W | "$BIN" audit /dev/stdin --format html >"$tmp/pipe.html" 2>/dev/null
check "a pipe's trail hash is the file's" grep -q "$sum" "$tmp/pipe.html"
"$BIN" audit - --format html <$W >"$tmp/dash.html" 2>/dev/null
check "'-' reads stdin, hash of what was parsed" grep -q "$sum" "$tmp/dash.html"
cat rules/containment.yaml | "$BIN" audit $W --rules - --format json >"$tmp/rules-stdin.json" 2>/dev/null
check "--rules - reads stdin" grep -q '"verdict"' "$tmp/rules-stdin.json"
"$BIN" audit - --rules - <$W >/dev/null 2>"$tmp/err"; rc=$?
check "stdin twice refused (rc $rc)" [ "$rc" -eq 2 ]
mkfifo "$tmp/in.fifo"; (cat $W >"$tmp/in.fifo" &)
out=$(timeout 20 "$BIN" validate "$tmp/in.fifo" 2>&1)
check "validate a FIFO (process substitution): $out" sh -c "echo '$out' | grep -q 'ok: track'"
cat $W | "$BIN" validate - >"$tmp/out" 2>&1
check "validate - reads stdin" grep -q '<stdin>: ok: track' "$tmp/out"
"$BIN" --help | grep -q . && "$BIN" audit --help | grep -q "'-' as a track or --rules reads standard input" && ok || ko "--help mentions '-'"

# --- 3. validate checks type and size before reading ---------------------------
for dev in /dev/zero /dev/urandom; do
  timeout 10 "$BIN" validate $dev >/dev/null 2>"$tmp/err"; rc=$?
  check "validate $dev refused at once (rc $rc)" [ "$rc" -eq 2 ]
  check "... unread, as a device" grep -q 'is a character device, not a regular file or a pipe: nothing was read' "$tmp/err"
done
# a pipe is still read to one byte past the limit (then refused as too large)
timeout 20 sh -c "head -c 16777300 /dev/zero | '$BIN' validate -" >/dev/null 2>"$tmp/err"; rc=$?
check "validate of a 16 MiB + 84 B pipe: refused (rc $rc)" [ "$rc" -eq 2 ]
check "... as too large" grep -q 'too large' "$tmp/err"
truncate -s 1T "$tmp/sparse.yaml" 2>/dev/null && {
  timeout 10 "$BIN" validate "$tmp/sparse.yaml" >/dev/null 2>&1; rc=$?
  check "validate 1 TB sparse file refused at once (rc $rc)" [ "$rc" -eq 2 ]
}
printf '{name: r, speed: {basis: measured_max}, entry_angle_deg: {min: 0.5, max: 12}, containment: {criterion: zenith}, fillets: {bend_inside_fillets: prohibited}}\n' >"$tmp/flow.yaml"
"$BIN" validate "$tmp/flow.yaml" >"$tmp/out" 2>&1
check "a flow-style rule set is a rule set: $(cat "$tmp/out")" grep -q "ok: rules 'r'" "$tmp/out"

# --- 5. every write is checked --------------------------------------------------
for cmd in "audit $W" "validate $W" "simulate --turn-radius 38 --fillet-radius 0.125 --speed 39.81 --angle 8" "--help" "audit --help"; do
  "$BIN" $cmd >/dev/full 2>"$tmp/err"; rc=$?
  check "$cmd >/dev/full: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
  check "$cmd >/dev/full: says so" grep -q 'write error on standard output' "$tmp/err"
done
"$BIN" audit $W >&- 2>"$tmp/err"; rc=$?
check "audit >&-: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
check "audit >&-: says so" grep -q 'write error on standard output' "$tmp/err"
( trap '' PIPE; "$BIN" simulate --turn-radius 38 --fillet-radius 0.125 --speed 39.81 --angle 8 --format csv \
    --sample-interval 1e-7 2>"$tmp/err"; echo $? >"$tmp/rc" ) | head -c10 >/dev/null
check "EPIPE: exit 2 (rc $(cat "$tmp/rc"))" [ "$(cat "$tmp/rc")" -eq 2 ]
check "EPIPE: says so" grep -q 'Broken pipe' "$tmp/err"

# --- 7. text output is safe for a terminal ------------------------------------------
esc=$(printf '\033')
sed -e "s/^name: .*/name: \"\\\\e]0;pwned\\\\a \\\\e[2J\"/" -e 's/- name: "16"/- name: "1\\n6"/' \
    -e 's/id: exit-inside/id: "aaaaaaaaaaaaaaaaaaaa\\u00e9\\u00e9\\u00e9"/' $W >"$tmp/evil.yaml"
"$BIN" validate "$tmp/evil.yaml" >"$tmp/v.out" 2>&1
check "validate's message holds no ESC" sh -c "! grep -q '$esc' '$tmp/v.out'"
check "validate's message shows it escaped" grep -q '\\e\]0;pwned' "$tmp/v.out"
"$BIN" audit "$tmp/evil.yaml" >"$tmp/evil.txt" 2>&1
check "text report holds no ESC or BEL" sh -c "! grep -q '[$esc$(printf '\007')]' '$tmp/evil.txt'"
check "a newline in a turn name does not break the table" grep -q '1\\n6' "$tmp/evil.txt"
check "the text report is valid UTF-8" iconv -f UTF-8 -t UTF-8 "$tmp/evil.txt" -o /dev/null
printf 'name: x\nturns: [\xff]\n' >"$tmp/bad-utf8.yaml"
"$BIN" validate "$tmp/bad-utf8.yaml" >/dev/null 2>"$tmp/err"
check "messages are valid UTF-8 whatever the input" iconv -f UTF-8 -t UTF-8 "$tmp/err" -o /dev/null

# --- 8. smaller defects ---------------------------------------------------------
"$BIN" validate -- $W >/dev/null 2>&1; rc=$?
check "-- ends the options (rc $rc)" [ "$rc" -eq 0 ]
cp $W "$tmp/-dash.yaml"
(cd "$tmp" && "$BIN" validate -- -dash.yaml >/dev/null 2>&1); rc=$?
check "-- then a file named -dash.yaml (rc $rc)" [ "$rc" -eq 0 ]
set --; i=0; while [ $i -lt 300 ]; do set -- "$@" $W; i=$((i + 1)); done
"$BIN" validate "$@" >"$tmp/out" 2>&1; rc=$?
check "300 files accepted (rc $rc)" [ "$rc" -eq 0 ] && check "300 files validated" [ "$(grep -c 'ok: track' "$tmp/out")" -eq 300 ]
set --; i=0; while [ $i -lt 300 ]; do set -- "$@" "$tmp/missing-$i.yaml"; i=$((i + 1)); done
"$BIN" audit "$@" >/dev/null 2>"$tmp/err"; rc=$?
check "audit takes 300 track arguments, reports every missing one (rc $rc)" \
  [ "$rc" -eq 2 ] && check "... all 300 of them" [ "$(grep -c 'cannot open' "$tmp/err")" -eq 300 ]
set --
out=$("$BIN" simulate --turn-radius 38 --fillet-radius 0.125 --speed 39.81 --angle 7.7004 2>&1; \
      "$BIN" sensitivity --turn-radius 38 --fillet-radius 0.125 --speed 39.81 --angle 8 2>&1)
check "no -0.0000 printed" sh -c "! echo '$out' | grep -q -- '-0\.0000'"
(cd "$tmp" && "$BIN" audit "$ROOT/$W" >/dev/null 2>"$tmp/err"); rc=$?
check "default rules missing: exit 2 (rc $rc)" [ "$rc" -eq 2 ]
check "... says the path is relative to the working directory" grep -q 'relative to the working directory' "$tmp/err"

finish cli_output
