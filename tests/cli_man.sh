#!/bin/sh
# The manual page doc/trackaudit.1: it renders with man-db's
# `MANWIDTH=80 man --warnings -l` with nothing on stderr and no line wider than
# 80 columns (groff does not warn about a no-fill line that overflows), it
# names the version of the VERSION file, and it documents every command of
# `trackaudit --help` and every option of every `trackaudit COMMAND --help`.
# man (Debian package man-db) is installed by `make deps`; without it the suite
# is skipped (exit 77), or fails when CI=true.
. tests/cli_lib.sh
page=doc/trackaudit.1

need man man-db || { finish cli_man; exit; }

MANWIDTH=80 man --warnings -l "$page" >"$tmp/page.txt" 2>"$tmp/warn"; rc=$?
check "man -l renders the page (rc $rc)" [ "$rc" -eq 0 ]
if [ -s "$tmp/warn" ]; then ko "man --warnings: $(head -5 "$tmp/warn")"; else ok; fi
wide=$(awk 'length > 80 { n++ } END { print n + 0 }' "$tmp/page.txt")
check "no rendered line wider than 80 columns ($wide are)" [ "$wide" -eq 0 ]
for sec in NAME SYNOPSIS DESCRIPTION COMMANDS "EXIT STATUS" ENVIRONMENT FILES EXAMPLES LICENSE "SEE ALSO"; do
  check "section $sec" grep -q "^$sec\$" "$tmp/page.txt"
done
for code in 0 1 2 3; do
  check "exit status $code" sh -c "sed -n '/^EXIT STATUS/,/^ENVIRONMENT/p' '$tmp/page.txt' | grep -q '^       $code  '"
done
has "$tmp/page.txt" TRACKAUDIT_DATA
has "$tmp/page.txt" SOURCE_DATE_EPOCH
version=$(cat VERSION)
check "the page's version is VERSION's ($version)" grep -q "^\.TH TRACKAUDIT 1 \"[^\"]*\" \"trackaudit $version\"" "$page"
check "--version prints VERSION's" sh -c "[ \"\$('$BIN' --version)\" = 'trackaudit $version' ]"

# every command and every option, in the page's source with \- as typed
# (the rendered text may hyphenate a long word at a line's end)
sed 's/\\-/-/g' "$page" >"$tmp/source"
"$BIN" --help >"$tmp/help"
commands=$(sed -n '/^commands:/,/^$/p' "$tmp/help" | awk 'NR > 1 && NF { print $1 }')
check "--help lists commands" [ -n "$commands" ]
for c in $commands; do
  check "the page has a subsection for '$c'" grep -q "^   $c\\( \\|,\\|\$\\)" "$tmp/page.txt"
  # the subsections whose title names the command (the physical options
  # are one subsection for four commands)
  awk -v c="$c" '/^\.SS/ { n = split(substr($0, 5), w, /[ ",:]+/); on = 0
                            for (i = 1; i <= n; i++) if (w[i] == c) on = 1 }
                 on' "$tmp/source" >"$tmp/sub"
  "$BIN" "$c" --help >"$tmp/chelp" 2>&1
  for o in $(grep -o -- '^  --*[a-z][a-z-]*\|^  -[a-z]' "$tmp/chelp" | sed 's/^  //' | sort -u); do
    [ "$o" = --help ] && continue
    check "'$c' option $o is in its subsection of the page" grep -q -- "$o" "$tmp/sub"
  done
done
# audit's report formats (ta_report_formats): the page lists the same ones, in
# the same order, as --help
choices=$("$BIN" audit --help | sed -n 's/^  --format \([a-z|]*\) .*/\1/p')
check "audit --help names its formats ($choices)" [ -n "$choices" ]
check "the page's audit --format lists $choices" \
  grep -qx -- ".BR --format \" \" $(echo "$choices" | sed 's/|/ | /g')" "$tmp/source"
finish cli_man
