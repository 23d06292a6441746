#!/bin/sh
# prefix_symbols.sh - the installed API's names (issue 27 item 5), applied to
# the source tree: every global symbol of libtrackaudit.a starts with ta_, and
# the headers that left include/ (internal now) or were merged into another
# are included by their new names.
#
#   tools/prefix_symbols.sh [--lib LIB] [--check]
#
# Run from the top of the tree.  It rewrites, in src/, tests/ and include/:
#   1. the global symbols of the library that lacked the prefix (NAMES below,
#      and with --lib LIB every other global symbol LIB defines without it):
#      each whole word NAME becomes ta_NAME (sed word boundaries, so ta_NAME
#      and NAME_more are left alone; a file name NAME.c or NAME.h is kept);
#   2. the merged headers (ta_diag.h is ta_status.h, ta_sensitivity.h is
#      ta_search.h, ta_figures.h and ta_document.h are ta_report.h), wherever
#      they are named, then an include repeated in one file by that is dropped;
#   3. #include "H" of a header that moved from include/ to src/ (MOVED below)
#      becomes the path to it from the including file ("../dynamics/ta_cvode.h"),
#      and a file that uses the JSON primitives (no longer in ta_report.h) gets
#      #include of src/report/json.h;
#   4. files are written only when they change; in a file that changes, each
#      run of #include "..." lines is put in byte order.
# Running it twice changes nothing the second time (every rewrite removes
# what it matches), so it can be run again after a merge that brought code
# written against the old names.  --check changes nothing: it lists the files
# that a run would change and exits 1 if there are any.
set -eu

# the library's global symbols that had no ta_ prefix (nm -g --defined-only
# build/libtrackaudit.a, issue 27), but for yf_bool, yf_read_file, yf_tol_keys
# and yf_tol_units, which are static now (each was used by one file only)
NAMES='
doc_figure doc_figure_caption doc_flag_advice doc_params_text doc_walk
ride_angle_text ride_bank_order ride_engine_clone ride_engine_create ride_engine_free
ride_engine_resume ride_engine_run ride_engine_set_tolerance ride_engine_trace
ride_entry_json ride_margin_text ride_report_caption ride_report_json ride_report_text
ride_sled_frame ride_trace_free
rs_curvature_signed rs_eval rs_line_make rs_region_of rs_section_at rs_section_near
rs_smootherstep rs_toe_q rs_top_q
speed_report_caption speed_report_json speed_report_stderr speed_report_svg speed_report_text
svg_nice_axis svg_plot_write svg_xml_text track_figure_svg
yf_centreline_free yf_check_map yf_ctx_finish yf_ctx_init yf_error yf_field_bool
yf_field_enum yf_field_number yf_field_string yf_free yf_get yf_in_range yf_kind_name
yf_number yf_parse yf_parse_buffer yf_parse_path yf_path_index yf_path_key yf_range_text
yf_section_profile yf_section_station yf_show yf_show_text yf_string yf_tolerances
yf_tols_store yf_track_centreline
'
# headers merged into another: OLD NEW
MERGED='ta_diag.h:ta_status.h ta_sensitivity.h:ta_search.h ta_figures.h:ta_report.h ta_document.h:ta_report.h'
# headers moved from include/ (internal, not installed): NAME:DIRECTORY
MOVED='ta_cvode.h:src/dynamics ta_ensemble.h:src/dynamics ta_input.h:src/io ta_output.h:src/io
ta_sha256.h:src/io ta_text.h:src/base ta_solver.h:src/audit'
JSON_USE='\<ta_json_(string|number|key_number|key_string)\>'

lib= check=0
while [ $# -gt 0 ]; do
  case $1 in
    --lib) lib=$2; shift 2 ;;
    --check) check=1; shift ;;
    *) echo "usage: tools/prefix_symbols.sh [--lib LIB] [--check]" >&2; exit 2 ;;
  esac
done
[ -d src ] && [ -d include ] || { echo "prefix_symbols: run it from the top of the tree" >&2; exit 2; }
if [ -n "$lib" ]; then
  extra=$(nm -g --defined-only "$lib" | awk 'NF == 3 && $2 ~ /^[A-Z]$/ && $3 !~ /^ta_/ { print $3 }' | sort -u)
  NAMES="$NAMES $extra"
fi
alt=$(printf '%s\n' $NAMES | sort -u | paste -sd'|' -)

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
changed=0

# the sed program of 1 and 2 (one for every file)
# (printf, not echo: a shell's echo may read \1 as an octal escape)
{
  printf 's/\\<(%s)\\>/ta_\\1/g\n' "$alt"
  printf 's/\\<ta_(%s)\\.([ch])\\>/\\1.\\2/g\n' "$alt"
  for m in $MERGED; do
    old=${m%%:*} new=${m#*:}
    printf 's/\\<%s\\>/%s/g\n' "$(printf '%s' "$old" | sed 's/\./\\./g')" "$new"
  done
} >"$tmp/rename.sed"

files=$(find src tests include -type f \( -name '*.c' -o -name '*.h' -o -name '*.sh' -o -name '*.md' \) | LC_ALL=C sort)
for f in $files; do
  sed -E -f "$tmp/rename.sed" "$f" >"$tmp/new"
  # 3: moved headers, by their path from this file (not from include/: an
  # installed header cannot include an internal one)
  dir=$(dirname "$f")
  for m in $MOVED; do
    h=${m%%:*} home=${m#*:}
    grep -q "^[[:space:]]*#[[:space:]]*include[[:space:]]*\"$h\"" "$tmp/new" || continue
    [ "$dir" = "$home" ] && continue
    case $f in include/*)
      echo "prefix_symbols: $f includes $h, which is internal ($home/$h)" >&2; exit 1 ;;
    esac
    rel=$(realpath -m --relative-to="$dir" "$home/$h")
    sed -E "s|^([[:space:]]*#[[:space:]]*include[[:space:]]*)\"$h\"|\\1\"$rel\"|" "$tmp/new" >"$tmp/new2"
    mv "$tmp/new2" "$tmp/new"
  done
  # the JSON primitives' header, for a file that uses them without it
  case $f in
    src/report/json.[ch]|include/*|*.sh|*.md) ;;
    *)
      if grep -Eq "$JSON_USE" "$tmp/new" && ! grep -Eq '^#include "([./a-z]*/)?json\.h"' "$tmp/new"; then
        rel=$(realpath -m --relative-to="$dir" src/report/json.h)
        awk -v inc="#include \"$rel\"" '
          { line[NR] = $0 } /^#include "/ { last = NR }
          END { for (i = 1; i <= NR; i++) { print line[i]; if (i == last) print inc }
                if (!last) print inc }' "$tmp/new" >"$tmp/new2"
        mv "$tmp/new2" "$tmp/new"
      fi ;;
  esac
  # an #include "..." line repeated in one file (a merge makes two names one)
  awk '!(/^[[:space:]]*#[[:space:]]*include[[:space:]]*"/ && seen[$0]++)' "$tmp/new" >"$tmp/new2"
  mv "$tmp/new2" "$tmp/new"
  # in a file that changed, each run of #include "..." lines in byte order, as
  # the tree writes them ("../base/ta_assert.h" first)
  if ! cmp -s "$f" "$tmp/new" && [ "$f" != include/trackaudit.h ]; then # (it lists them by layer)
    LC_ALL=C awk '
      function flush(   i, j, v) {
        for (i = 2; i <= n; i++) { v = run[i]; for (j = i - 1; j > 0 && run[j] > v; j--) run[j + 1] = run[j]; run[j + 1] = v }
        for (i = 1; i <= n; i++) print run[i]
        n = 0
      }
      /^#include "/ { run[++n] = $0; next }
      { flush(); print }
      END { flush() }' "$tmp/new" >"$tmp/new2"
    mv "$tmp/new2" "$tmp/new"
  fi
  if ! cmp -s "$f" "$tmp/new"; then
    changed=$((changed + 1))
    if [ "$check" = 1 ]; then
      echo "would change: $f"
    else
      cat "$tmp/new" >"$f" # in place: the file keeps its mode
      echo "changed: $f"
    fi
  fi
done
echo "prefix_symbols: $changed file(s) $( [ "$check" = 1 ] && echo 'would change' || echo changed)"
[ "$check" = 0 ] || [ "$changed" -eq 0 ]
