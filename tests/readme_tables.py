#!/usr/bin/env python3
"""tests/readme_tables.py - the README's results tables against the program's
own JSON reports (tests/cli_readme.sh).  The README's figures are rounded for
reading: each is checked to the digits it prints (half a unit of its last
digit), each verdict and flag list exactly.

  readme_tables.py containment README.md REPORTS_DIR
      the table under rules/containment.yaml against REPORTS_DIR/NAME.json
      (the committed reports of `make audit`);
  readme_tables.py homologation README.md AUDIT.json
      the example design's table under rules/homologation.yaml against the JSON
      of `trackaudit audit tracks/example-design.yaml --rules homologation`.
Exit 0 when every row agrees, 1 with one line per disagreement."""
import json
import re
import sys

bad = []


def table_after(text, marker):
    """The rows (lists of cells) of the first Markdown table after marker."""
    i = text.index(marker)
    rows, seen = [], False
    for line in text[i:].splitlines()[1:]:
        if line.startswith('|'):
            seen = True
            cells = [c.strip() for c in line.strip().strip('|').split('|')]
            if not set(''.join(cells)) <= set('-'):
                rows.append(cells)
        elif seen:
            break
    return rows[1:]   # the header left out


def near(what, printed, value):
    """printed (a README figure) against value to half a unit of its last digit."""
    m = re.search(r'-?\d+(?:\.(\d+))?', printed)
    if not m:
        bad.append('%s: no number in %r' % (what, printed))
        return
    digits = len(m.group(1) or '')
    if value is None or abs(float(m.group(0)) - value) > 0.5 * 10 ** -digits + 1e-12:
        bad.append('%s: README %s, the report %s' % (what, m.group(0), value))


def verdict_cell(what, cell, section):
    """'FAIL: `A`, `B`' (or 'PASS') against the section's verdict and flags."""
    head, _, rest = cell.partition(':')
    flags = [f.strip().strip('`') for f in rest.split(',') if f.strip()]
    if head.strip() != section['verdict'] or flags != section['flags']:
        bad.append('%s: README %r, the report %s %s' % (what, cell, section['verdict'], section['flags']))


# README row (track and section cells) -> the report and its section id
CONTAINMENT = {
    ('whistler-2010 (as raced)', 'Turn 16 exit'): ('whistler-2010', 'exit-inside'),
    ('whistler-2010-after', 'Turn 16 exit'): ('whistler-2010-after', 'exit-inside'),
    ('whistler-2010-surveyed (synthetic survey of the design)', 'Turn 16 exit'):
        ('whistler-2010-surveyed', 'exit-inside'),
    ('whistler-2010-surveyed', 'built-up base, 0.30 m deep, 0.12 m high (illustrative)'):
        ('whistler-2010-surveyed', 'built-up-base'),
    ('whistler-like (illustrative reconstruction)', 'Turn 16 exit, at 1412 m (plan radius 94 m)'):
        ('whistler-like', 't16-exit-inside'),
}


def containment(readme, reports):
    rows = table_after(readme, 'Under `rules/containment.yaml` (the default rules):')
    seen = 0
    for track, sec, speed, crit, worst, wall, verdict in rows:
        what = '%s / %s' % (track, sec)
        if (track, sec) not in CONTAINMENT:
            t = json.load(open('%s/%s.json' % (reports, track.split(' ')[0])))['tracks'][0]
            m = re.match(r'(\d+) sections$', sec)
            if not m or int(m.group(1)) != len(t['sections']) or \
               verdict != '%d PASS, %d FAIL' % (t['pass'], t['fail']):
                bad.append('%s: README %r / %r, the report %d sections, %d PASS, %d FAIL' %
                           (what, sec, verdict, len(t['sections']), t['pass'], t['fail']))
            seen += 1
            continue
        name, sid = CONTAINMENT[(track, sec)]
        s = [x for x in json.load(open('%s/%s.json' % (reports, name)))['tracks'][0]['sections']
             if x['id'] == sid][0]
        near(what + ' speed', speed, s['speed_mps'])
        if crit.startswith('none'):
            if s['critical_angle_deg'] is not None:
                bad.append('%s: README no critical angle, the report %s' % (what, s['critical_angle_deg']))
        else:
            near(what + ' critical angle', crit, s['critical_angle_deg'])
        near(what + ' worst zenith', worst, s['worst_zenith_height_m'])
        if ' at ' in worst:
            near(what + ' its angle', worst.split(' at ')[1], s['worst_angle_deg'])
        near(what + ' exit wall', wall, s['exit_wall_height_m'])
        head, sep, rest = verdict.partition(':')   # the flags unquoted in this table
        verdict_cell(what, head + (':' + re.sub(r'([A-Z_]{4,})', r'`\1`', rest) if sep else ''), s)
        seen += 1
    if seen != len(CONTAINMENT) + 1:
        bad.append('containment table: %d rows checked, %d expected' % (seen, len(CONTAINMENT) + 1))


def homologation(readme, audit):
    t = json.load(open(audit))['tracks'][0]
    by_id = {s['id']: s for s in t['sections']}
    rows = table_after(readme, 'Under `rules/homologation.yaml` (the predicted speed')
    if len(rows) != len(t['sections']):
        bad.append('homologation table: %d rows, the report %d locations' % (len(rows), len(t['sections'])))
    for loc, side, stations, curve, entry, speed, crit, hw, verdict in rows:
        sid = loc.replace(' (named)', '')
        s = by_id.get(sid)
        if s is None:
            bad.append('%s: no such location in the report' % loc)
            continue
        what = sid
        if side != s['side']:
            bad.append('%s: README side %s, the report %s' % (what, side, s['side']))
        a, b = stations.split('-')
        near(what + ' from', a, s['station_from_m'])
        near(what + ' to', b, s['station_to_m'])
        if curve != (str(s['curve']) if s.get('curve') else '-'):
            bad.append('%s: README curve %s, the report %s' % (what, curve, s.get('curve')))
        ce = s['computed_entry']
        if entry.startswith('not reached'):
            if ce['reached']:
                bad.append('%s: README not reached, the report reached' % what)
            near(what + ' rides', entry.split('(')[1], ce['rides'])
        else:
            ang, at = entry.split(' deg at ')
            near(what + ' computed entry', ang, ce['worst_angle_deg'])
            near(what + ' its station', at, ce['station_m'])
            near(what + ' its speed', speed, ce['speed_mps'])
        if crit != '-':
            near(what + ' critical', crit, s['critical_angle_deg'])
        hz, wall = hw.split(' / ')
        near(what + ' h_z', hz, s['worst_zenith_height_m'])
        near(what + ' wall', wall, s['exit_wall_height_m'])
        verdict_cell(what, verdict, s)


def main():
    kind, readme_path, against = sys.argv[1:4]
    readme = open(readme_path).read()
    (containment if kind == 'containment' else homologation)(readme, against)
    for b in bad:
        print('README disagrees: ' + b)
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())
