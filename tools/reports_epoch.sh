#!/bin/sh
# reports_epoch.sh - the date of the reports, in seconds since 1970 (the
# SOURCE_DATE_EPOCH convention of reproducible-builds.org), on stdout:
#
#   in a git checkout whose audit inputs (tracks/*.yaml, the profile CSVs
#   tracks/*.csv at any depth, rules/*.yaml) have no
#   uncommitted change: the time of the last commit that changed an input, so
#   that auditing unchanged inputs rewrites the reports byte for byte;
#   otherwise (an input was edited, or no git): nothing, and the audit keeps
#   the date of a track's reports that would change only in their date, and
#   dates the others now (HACKING.md, "Reports").
#
# The one home of the reports' date: `make audit`, `make reports` and
# tests/cli_reports.sh all ask this script.
set -f  # the patterns are for git, not the shell
inputs="tracks/*.yaml tracks/*.csv rules/*.yaml"  # a git pathspec * crosses /
git rev-parse --is-inside-work-tree >/dev/null 2>&1 || exit 0
[ -z "$(git status --porcelain --untracked-files=all -- $inputs 2>/dev/null)" ] || exit 0
git log -1 --format=%ct -- $inputs 2>/dev/null
