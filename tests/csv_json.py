#!/usr/bin/env python3
"""csv_json.py CSV JSON: the CSV audit report says what the JSON report of the
same run says, item by item.  Parsed with the csv module (RFC 4180), compared
with json's values: one row per section of every track, in the JSON's order;
every column a key of the JSON (a nested object's key prefixed with its name:
worst_case_margin_m is sections[].worst_case.margin_m, track_verdict is
tracks[].verdict); a number equal to the JSON's bit for bit (both are written
%.10g from the same double), a null an empty field, a boolean true or false,
the flags joined by spaces.  A key the JSON writes only where it applies (the
sled's errors box point of computed_entry, under rules that ride the sled) is
an empty field where the JSON has none; profile_* is sections[].profile (a
surveyed section's, absent without a survey: every profile column empty).
Exit 0, or 1 with every difference printed."""
import csv
import json
import sys

NESTED = ("geometry", "worst_case", "computed_entry", "profile")
# keys the JSON writes only under the sled (computed_entry "model": "sled")
SLED_ONLY = {"computed_entry": ("late_steer_s", "heading_kick_deg", "kick_station_m", "aim_offset_m", "grip")}
TRACK = {"track": "name", "track_file": "file", "track_verdict": "verdict"}


def expected(track, section, column):
    if column in TRACK:
        return True, track[TRACK[column]]
    if column in section:
        return True, section[column]
    for obj in NESTED:
        if column.startswith(obj + "_"):
            o = section.get(obj)
            key = column[len(obj) + 1:]
            if o is None:  # the object is null: so is every column of it
                return True, None
            if key in o:
                return True, o[key]
            if key in SLED_ONLY.get(obj, ()) and o.get("model") != "sled":
                return True, None
    return False, None


def same(field, want):
    if want is None:
        return field == ""
    if isinstance(want, bool):
        return field == ("true" if want else "false")
    if isinstance(want, list):
        return field == " ".join(want)
    if isinstance(want, (int, float)):
        try:
            return float(field) == float(want)
        except ValueError:
            return False
    return field == want


def main(csv_path, json_path):
    with open(json_path) as f:
        report = json.load(f)
    with open(csv_path, newline="") as f:
        rows = list(csv.reader(f, strict=True))
    header, rows = rows[0], rows[1:]
    items = [(t, s) for t in report["tracks"] for s in t["sections"]]
    bad = []
    if len(rows) != len(items):
        bad.append("%d rows for %d judged items" % (len(rows), len(items)))
    if len(set(header)) != len(header):
        bad.append("a column named twice: %s" % header)
    for n, (row, (t, s)) in enumerate(zip(rows, items), 1):
        if len(row) != len(header):
            bad.append("row %d: %d fields for %d columns" % (n, len(row), len(header)))
            continue
        for column, field in zip(header, row):
            known, want = expected(t, s, column)
            if not known:
                bad.append("column %s: no such key in the JSON" % column)
            elif not same(field, want):
                bad.append("row %d (%s) %s: %r, the JSON %r" % (n, s["id"], column, field, want))
    for b in bad[:20]:
        print(b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
