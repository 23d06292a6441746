#!/usr/bin/env python3
# tools/example_banks.py - rewrites the centreline.cross_sections block of
# tracks/example-design.yaml (ILLUSTRATIVE) from its curves, by the rule a
# designer of a track for steered sleds would draw (issue 26):
#   - a 1.4 m floor; in the straights 10 cm fillets and 1.2 m walls on both sides;
#   - in each curve a bank on its outer side, its corner radius by the curve's
#     radius (2.5 m below 30 m, 2.0 m below 45 m, else 1.5 m) and its wall 1 m
#     above the arc's top (curve 4's 2 m: built high behind section s1-right), and
#     a 10 cm fillet with a 1.2 m wall on its inner side;
#   - a bank starts to form LEAD (15) m before its curve (or at the previous
#     curve's end, whichever is later) and is full at the end of the curve's entry
#     transition; it is held HOLD (10) m past the curve's end and blends out over
#     the next BLEND (20) m, or, where the straight is shorter than that, it is
#     held until the next curve's bank starts to form and blends into that curve's
#     inside fillet meanwhile;
#   - the outrun's right wall squared off from 1,340 m.
# What was measured on the way (the sled's nominal ride, `trackaudit ride
# tracks/example-design.yaml --rules homologation`): with the banks forming only
# over their curves' entry transitions, a bank that grows from the straight's
# 10 cm fillet under a sled that the feed-forward has already sent to that wall
# leaves it AIRBORNE (curve 5's entry at 400.8 m: the arc flattens under it);
# starting the bank 15 m before the curve, the sled rides to the finish.
# Usage: python3 tools/example_banks.py [tracks/example-design.yaml]
import sys

LEAD, HOLD, BLEND = 15.0, 10.0, 20.0
FILLET, WALL = 0.10, 1.2
SQUARED_FROM = 1340.0
HIGH = {4: 2.0}   # curve number: the wall's height above its arc's top, where not 1 m


def bank_radius(r):
    return 2.5 if r < 30.0 else (2.0 if r < 45.0 else 1.5)


def curves_of(text):
    """The centreline's curves, read from their flow mappings (the file is ours)."""
    out = []
    in_curves = False
    for line in text.splitlines():
        s = line.strip()
        if s.startswith('curves:'):
            in_curves = True
            continue
        if in_curves:
            if not s.startswith('- {'):
                if out:
                    break
                continue
            body = s[s.index('{') + 1:s.index('}')]
            kv = dict(p.split(':', 1) for p in body.split(','))
            kv = {k.strip(): v.strip() for k, v in kv.items()}
            out.append({'start': float(kv['start']), 'length': float(kv['length']),
                        'radius': float(kv['radius']), 'direction': kv['direction'],
                        'transition': float(kv['transition'])})
    return out


def sections(curves):
    plain = {'left': (FILLET, WALL), 'right': (FILLET, WALL)}
    ends = [c['start'] + c['length'] for c in curves]
    forms = [max(c['start'] - LEAD, ends[i - 1] if i else 0.0) for i, c in enumerate(curves)]
    rows = [(0.0, plain, '')]
    for i, c in enumerate(curves):
        outer = 'right' if c['direction'] == 'left' else 'left'
        inner = 'left' if outer == 'right' else 'right'
        rb = bank_radius(c['radius'])
        full = {outer: (rb, round(rb + HIGH.get(i + 1, 1.0), 2)), inner: (FILLET, WALL)}
        rows.append((forms[i], None, ''))   # what was there, held until the bank starts to form
        rows.append((c['start'] + c['transition'], full,
                     'curve %d: radius %g m, %s, from %g m; its bank full' %
                     (i + 1, c['radius'], c['direction'], c['start'])))
        nxt = forms[i + 1] if i + 1 < len(curves) else SQUARED_FROM
        if nxt - ends[i] >= HOLD + BLEND:
            rows.append((ends[i] + HOLD, full, ''))
            rows.append((ends[i] + HOLD + BLEND, plain, ''))
    out = []
    for st, sd, cm in rows:
        if sd is None:
            sd = out[-1][1]
        if out and abs(out[-1][0] - st) < 1e-9:
            out[-1] = (st, out[-1][1], out[-1][2] or cm)
            continue
        out.append((st, sd, cm))
    out = [o for o in out if o[0] < SQUARED_FROM]
    last = out[-1][1]
    out.append((SQUARED_FROM, {'left': last['left'], 'right': (0.0, last['right'][1])},
                "the outrun's right wall squared off"))
    lines = []
    for st, sd, cm in out:
        (lr, lh), (rr, rh) = sd['left'], sd['right']
        line = ('    - {station: %.1f, left: {corner_radius: %g, height: %g}, '
                'right: {corner_radius: %g, height: %g}}' % (st, lr, lh, rr, rh))
        lines.append(line + ('   # ' + cm if cm else ''))
    return '\n'.join(lines) + '\n'


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else 'tracks/example-design.yaml'
    text = open(path).read()
    head = text.index('  cross_sections:')
    start = text.index('\n', head) + 1
    end = text.index('speed_model:', start)
    block = sections(curves_of(text))
    open(path, 'w').write(text[:start] + block + text[end:])


if __name__ == '__main__':
    main()
