#!/usr/bin/env python3
# tools/whistler_like.py - writes tracks/whistler-like.yaml, the ILLUSTRATIVE
# Whistler-like reconstruction of issue 26 (item 5): public figures where there
# are any (1,450 m, 152 m of drop, 16 curves; Turn 16 as the paper's Table 1 and
# text), invented values everywhere else, each labelled so in the file.
#
# What the file is built to show (doc/physics.md section 11, "A Whistler-like
# reconstruction"; tests/test_whistler_like.c holds it to both):
#   - ridden by the steered sled with the expert driver and no error (grip at the
#     track's lowest, 0.3) it reaches the finish and meets no inside fillet of
#     Turn 16;
#   - under rules/homologation.yaml (section 11's driver-error envelope) the
#     audit meets Turn 16's inside exit fillet at 8 deg or more and FAILS it over
#     the 1 m outside exit wall.
#
# The redrawn exits (the change from the draft, doc/whistler-like-draft.yaml,
# whose nominal sled met Turn 16's inside fillet at 10.9 deg where its 3 m bank
# blended out under the sled).  What was measured on the way (the sled's nominal
# ride, trackaudit ride --model sled):
#   - a bank that blends to a fillet (its corner radius shrinking) while the sled
#     is still on it sweeps the sled inwards and then leaves it: AIRBORNE, at
#     every curve with 20-35 m transitions; a wall lowered with its bank leaves a
#     sled still high above it (OVERTOPPED or AIRBORNE);
#   - a bank held to the curve's end and blended out over the straight after it
#     (the draft) lets a sled that comes down late cross the floor into the
#     inside fillet at 5-9 deg, at almost every curve;
#   - a curve's outside bank that forms only over its entry transition leaves a
#     skid into the outside fillet before it (1-4 deg).
# So: each bank starts to form `pre` (30) m before its curve, while the previous
# curve's bank, on the other side, blends into this curve's inside fillet: in an
# S-bend a sled coming down off one bank rides up the next one (30 m
# transitions; no contact on the nominal ride).  Turn 16, the last curve, into
# the finish: 45 m transitions, a 2 m bank whose wall is cut down to the paper's
# 1 m 20 m before the curve's end with the arc kept, the arc then blended to a
# 10 cm fillet over 18 m (15-20 m rode clean; 12 m overtopped, 25 m went
# airborne; a 3 m bank cut 5 m before the end met the inside fillet at 7.6 deg
# just past the finish, measured with an 80 m outrun, runout=80).
#
# Usage: python3 tools/whistler_like.py [KEY=VALUE ...] [out.yaml]
#   keys (for measurements; the defaults write the committed file): drag (m^2),
#   T (the transitions of curves 1-15, m), core (their constant parts' scale),
#   bank (their banks' corner radius, m), pre (how far before a curve its bank
#   starts to form, m), T16, core16 (Turn 16's transitions and constant part, m),
#   bank16 (its bank, m), cut16 (its outside wall is 1 m this far before the
#   curve's end, m), post16 (the cut-down bank blends to a fillet over this after
#   it, m), st16 (the declared section's station, m), wall (how far the walls of
#   curves 1-15 stand above their banks' arcs, m), runout (a longer outrun, m)
import math, sys

P = {'drag': 0.055, 'T': 30.0, 'core': 0.5, 'bank': 2.0, 'pre': 30.0,
     'T16': 45.0, 'core16': 20.0, 'bank16': 2.0, 'cut16': 20.0, 'post16': 18.0, 'st16': 1412.0, 'runout': 0.0, 'wall': 1.0}
out_path = 'tracks/whistler-like.yaml'
for a in sys.argv[1:]:
    if '=' in a:
        k, v = a.split('=', 1)
        if k not in P:
            sys.exit("whistler_like.py: unknown key %s (known: %s)" % (k, ', '.join(P)))
        P[k] = float(v)
    else:
        out_path = a
T, T16 = P['T'], P['T16']

LENGTH = 1450.0   # public: the track's length
# [station m, grade %]; illustrative, scaled to the public 152 m of drop
grade = [(0, 4), (30, 17), (300, 15), (700, 12), (1000, 10), (1250, 6), (1330, 2), (1400, 0.5), (1425, 0), (1450, -8)]
# length (before the transitions are added), radius, direction; illustrative
spec = [(65, 40, 'left'), (70, 30, 'right'), (65, 35, 'left'), (80, 45, 'right'), (65, 30, 'left'),
        (70, 40, 'right'), (85, 30, 'left'), (65, 45, 'right'), (65, 40, 'left'), (70, 35, 'right'),
        (75, 50, 'left'), (65, 45, 'right'), (70, 55, 'left'), (60, 60, 'right'), (60, 50, 'left')]
spec = [(2 * T + P['core'] * (L - 50.0), R, d) for L, R, d in spec]
L16 = 2 * T16 + P['core16']
END16 = 1430.0   # Turn 16's end: near the bottom of the track, as the paper says (illustrative)
# the 15 curves before Turn 16 laid out from 50 m with equal straights between them and before it
gap = (END16 - L16 - 50.0 - sum(L for L, R, d in spec)) / 15.0
curves = []
at = 50.0
for L, R, d in spec:
    curves.append((at, L, R, d))
    at += L + gap
curves.append((END16 - L16, L16, 38.0, 'right'))   # Turn 16: the paper's 38 m


GRADE_KNOTS = list(grade)


def G(s):
    for (a, ga), (b, gb) in zip(grade, grade[1:]):
        if a <= s <= b:
            return (ga + (gb - ga) * (s - a) / (b - a)) / 100
    return grade[-1][1] / 100


def total_drop():
    d = 0.0
    n = 14500
    for i in range(n):
        g = G((i + 0.5) * LENGTH / n)
        d += LENGTH / n * g / math.sqrt(1 + g * g)
    return d


# the grades above Turn 16 scaled so that the drop is the public 152 m (to 0.05 m)
DROP = 152.0
for _ in range(20):
    d = total_drop()
    if abs(d - DROP) < 0.01:
        break
    upper = sum(LENGTH / 14500 * G((i + 0.5) * LENGTH / 14500) for i in range(14500) if (i + 0.5) * LENGTH / 14500 < 1330)
    f = 1.0 - (d - DROP) / upper
    grade = [(s, round(g * f, 2) if s < 1330 else g) for s, g in grade]
drop = total_drop()
if P['runout'] > 0:   # a measurement's longer outrun (not in the committed file)
    grade.append((LENGTH + P['runout'], grade[-1][1]))

out = []
w = out.append
w("# ILLUSTRATIVE Whistler-like reconstruction (issue 26, item 5; written by")
w("# tools/whistler_like.py): NOT a survey of the Whistler Sliding Centre, and no result")
w("# on this file is a statement about the real track.")
w("#")
w("# PUBLIC (and used): the length (about 1,450 m), the drop (152 m) and the number of")
w("# curves (16) as the public descriptions of the track give them; Turn 16 as the paper")
w("# (Hubbard, \"Luge Track Safety\") gives it: radius 38 m at the collision, inside fillet")
w("# 0.125 m, outside exit wall 1 m (\"estimated from photographs\"), 23.4 m from the")
w("# fillet, the floor level there (the average 0.105 downgrade reverts to uphill), the")
w("# accident speed 39.81 m/s, the design maximum 37.86 m/s and the measured 42.78 m/s")
w("# (the Coroner's report as the paper quotes it).")
w("# PUBLIC (and not used): the paper's minimum radius of Turn 16, about 33 m (the curve")
w("# here has 38 m throughout its constant part).  No split positions or split times")
w("# were at hand in a public source, so the file has no `timing:`; the only speed on")
w("# the line that is public is Turn 16's 39.81 m/s.")
w("# INVENTED (illustrative, chosen to be plausible and to give the public figures):")
w("# the grade table, the other 15 curves' radii, lengths, directions and positions,")
w("# every transition, every bank, wall and floor width, the friction and drag area.")
w("# Turn 16's exit is drawn as a designer would (the draft's was not: its 3 m bank")
w("# blended out under a sled still high on it, which came down across the floor into")
w("# the inside fillet at 10.9 deg): 45 m transitions, the bank's wall cut down to the")
w("# paper's 1 m in the exit transition with the arc kept, the arc blended to a fillet")
w("# once the sled is on the floor (below, and doc/physics.md section 11).")
w("# What the file is for: an expert driver with no error (the steered sled's nominal)")
w("# meets no fillet anywhere; the driver errors of rules/homologation.yaml meet")
w("# Turn 16's inside exit fillet at 8 deg or more and fail it over the 1 m wall")
w("# (tests/test_whistler_like.c; README.md gives the figures).")
w("name: Whistler-like reconstruction (illustrative)")
w("state: illustrative reconstruction from public figures; not a survey")
w("sources:")
w("  - \"public descriptions of the Whistler Sliding Centre: about 1,450 m, 152 m of drop, 16 curves\"")
w("  - \"M. Hubbard, Luge Track Safety (the paper), Table 1: Turn 16 radius 38 m at the collision, fillet 0.125 m, exit wall 1 m, 23.4 m; slope 0\"")
w("  - \"Paper, Methods: accident speed 39.81 m/s at Turn 16; Coroner's report as quoted there: design 37.86 m/s, measured 42.78 m/s\"")
w("  - \"no public split positions or times used (none at hand): no timing\"")
w("  - \"illustrative: every other number (grades, the other curves, transitions, banks, walls, floor, friction, drag), chosen to give those figures\"")
w("speeds:")
w("  design_max: 37.86     # m/s; public: 136.3 km/h, the design maximum (Coroner's report, quoted in the paper)")
w("  measured_max: 42.78   # m/s; public: the top speed reached by 2009 (Coroner's report, quoted in the paper)")
w("speed_model:")
w("  friction: 0.0042          # the measured runner friction doc/physics.md section 9 quotes (0.0042 +- 0.0009)")
w("  drag_area: %.3f           # m^2; illustrative, chosen so that the nominal sled runs 39.7 m/s at Turn 16's exit" % P['drag'])
w("  grip: [0.3, 0.5]          # the steered sled's mu_lat: doc/physics.md section 11's range (assumed)")
w("  grip_slip_speed: 0.1      # m/s; section 11's v_c (assumed)")
w("centreline:")
w("  start_speed: 4.0          # m/s after the push-off; illustrative")
w("  grade:                    # [station m, grade %%]; illustrative; %.1f m of drop to 1,450 m (public: 152 m)" % drop)
for s, g in grade:
    w("    - [%.1f, %.2f]" % (s, g))
w("  curves:                   # illustrative except Turn 16's radius (38 m: the paper's Table 1)")
for i, (s, L, R, d) in enumerate(curves):
    t = T16 if i == 15 else T
    w("    - {start: %.1f, length: %.1f, radius: %.1f, direction: %s, transition: %.1f}   # curve %d" % (s, L, R, d, t, i + 1))
w("  # The surface, ILLUSTRATIVE: a 1.5 m floor; 10 cm fillets and 1.2 m walls on every")
w("  # curve's inside; on each curve's outer side a %.1f m bank (real tracks: 1-3 m), its" % P['bank'])
w("  # wall 1 m above the arc, starting to form %.0f m before the curve and full at the end" % P['pre'])
w("  # of the entry transition, while the previous curve's bank on the other side blends")
w("  # into this curve's inside fillet: a bank stays under the sled through its curve's")
w("  # exit and the S-bend's crossing (a sled coming down off one bank rides up the next")
w("  # one instead of crossing the floor into a fillet).  Turn 16 (the last curve, into")
w("  # the finish): %.0f m transitions, a %.1f m bank with its wall 2 m above the arc; the" % (T16, P['bank16']))
w("  # inside fillet 0.125 m (the paper) from the curve's entry to the finish; in the exit")
w("  # the bank's wall is cut down to the paper's 1 m outside wall %.0f m before the curve's" % P['cut16'])
w("  # end (the arc kept under a sled still on it), and the arc blends to a 10 cm fillet")
w("  # over the %.0f m after that, the wall staying 1 m to the finish." % P['post16'])
w("  floor_width: 1.5          # m; illustrative")
w("  cross_sections:           # illustrative")


XS = []


def sec(st, left, right, note=''):
    XS.append((st, left, right))
    w("    - {station: %.1f, left: {corner_radius: %.3f, height: %.2f}, right: {corner_radius: %.3f, height: %.2f}}%s"
      % (st, left[0], left[1], right[0], right[1], note))


plain = (0.10, 1.2)
state = {'left': plain, 'right': plain}   # the walls as the last station left them
sec(0.0, plain, plain)
for i, (s, L, R, d) in enumerate(curves):
    last = i == 15
    t = T16 if last else T
    rb = P['bank16'] if last else P['bank']
    bank = (rb, rb + (2.0 if last else P['wall']))
    inner = (0.125, 1.2) if last else (0.10, 1.2)
    outer_side = 'left' if d == 'right' else 'right'
    inner_side = 'right' if d == 'right' else 'left'

    def emit(st, o, inn, note=''):
        state[outer_side], state[inner_side] = o, inn
        sec(st, state['left'], state['right'], note)
    note = "   # curve %d: radius %g m, %s" % (i + 1, R, d)
    # the previous curve's bank (this curve's inside) held to here, then both
    # sides change over the entry transition
    sec(s - P['pre'], state['left'], state['right'], note)
    emit(s + t, bank, inner)
    emit(s + L - t, bank, inner)
    if last:
        # the exit: the bank's wall cut down to the paper's 1 m (the arc kept, so the
        # surface does not sweep a sled still on it inwards), then the arc blended to
        # a 10 cm fillet once the sled is on the floor
        emit(s + L - P['cut16'], (rb, 1.0), inner, note="   # Turn 16's exit: the bank cut down to the paper's 1 m outside wall")
        emit(s + L - P['cut16'] + P['post16'], (0.10, 1.0), inner)


def smooth(f):
    return f * f * f * (10 - 15 * f + 6 * f * f)


def wall_at(st, side):
    """the side's (corner_radius, height) at station st, blended as the loader does"""
    k = 1 if side == 'left' else 2
    if st <= XS[0][0]:
        return XS[0][k]
    for a, b in zip(XS, XS[1:]):
        if a[0] <= st <= b[0]:
            f = smooth((st - a[0]) / (b[0] - a[0]))
            return tuple(x + (y - x) * f for x, y in zip(a[k], b[k]))
    return XS[-1][k]


def curvature_at(st):
    for s0, L, R, d in curves:
        t = T16 if (s0, L, R, d) == curves[-1] else T
        if s0 <= st <= s0 + L:
            u = min(st - s0, s0 + L - st)
            return (min(1.0, u / t) if t > 0 else 1.0) / R
    return 0.0


ST16 = P['st16']
K16 = curvature_at(ST16)
R16 = 1.0 / K16 - 0.75 if K16 > 0 else float('inf')
H16 = wall_at(ST16, 'left')[1]
print("Turn 16's section at %.1f m: plan radius at the inside toe %.2f m, outside wall %.3f m, grade %.2f %%"
      % (ST16, R16, H16, 100 * G(ST16)))
w("turns:")
w("  - name: \"16\"")
w("    sections:")
w("      - id: t16-exit-inside")
w("        side: right                # the inside of Turn 16 (a right curve)")
w("        station: %.1f            # m; illustrative: in Turn 16's exit transition, where the outside wall is down to 1 m;" % P['st16'])
w("                                   # it names the inside wall's fillet location (from Turn 16's entry to the finish)")
w("        turn_radius: %.1f          # m; the surface's plan radius at the inside toe there (the paper's 38 m is the curve's)" % R16)
w("        fillet_radius: 0.125       # m; the paper's Table 1")
w("        slope: 0.0                 # rad; the paper's Table 1 (estimated): level here")
w("        in_bend: true")
w("        exit_wall_height: 1.0      # m; the paper's Table 1 (estimated from photographs)")
w("        exit_wall_distance: 23.4   # m; the paper's Table 1")
w("        speed: 39.81               # m/s; the accident speed (the paper)")
text = "\n".join(out) + "\n"
open(out_path, 'w').write(text)
print("drop %.2f m, straights %.1f m" % (drop, gap))
