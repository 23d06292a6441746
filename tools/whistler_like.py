#!/usr/bin/env python3
# tools/whistler_like.py - writes doc/whistler-like-draft.yaml, the ILLUSTRATIVE
# Whistler-like reconstruction of issue 26 (item 5), a DRAFT: from public figures
# (1,450 m, 152 m of drop, 16 curves; Turn 16 as the paper's Table 1) and invented
# values elsewhere.  Not in tracks/ (it would join every `make audit` and re-date
# every committed report) until its Turn 16 behaves as section 11 says it should:
# ridden with the nominal sled at its 1-D speed it meets Turn 16's inside fillet
# already (doc/physics.md section 11, and the commit that added it, give the numbers).
# Usage: python3 tools/whistler_like.py [drag_area grade_scale pre_blend_m blend_out_m bank16_m wall16_m out.yaml]
import math, sys
drag = float(sys.argv[1]) if len(sys.argv) > 1 else 0.065
scale = float(sys.argv[2]) if len(sys.argv) > 2 else 1.0
grade = [(0, 4), (30, 17), (300, 15), (700, 12), (1000, 10), (1250, 6), (1330, 1), (1390, 0), (1420, -4), (1450, -8)]
grade = [(s, g * scale if s < 1330 else g) for s, g in grade]
curves = [  # start, length, radius, dir
    (60, 50, 40, 'left'), (140, 60, 30, 'right'), (230, 55, 35, 'left'), (310, 70, 45, 'right'),
    (410, 55, 30, 'left'), (490, 60, 40, 'right'), (580, 80, 30, 'left'), (690, 55, 45, 'right'),
    (775, 55, 40, 'left'), (860, 60, 35, 'right'), (950, 70, 50, 'left'), (1045, 55, 45, 'right'),
    (1125, 60, 55, 'left'), (1210, 50, 60, 'right'), (1280, 45, 50, 'left'), (1345, 60, 38, 'right')]
T = 20.0
RB16 = float(sys.argv[5]) if len(sys.argv) > 5 else 3.0
WALL16 = float(sys.argv[6]) if len(sys.argv) > 6 else 3.0
PRE = float(sys.argv[3]) if len(sys.argv) > 3 else 0.0   # the bank starts blending in this far before the curve
BLEND = float(sys.argv[4]) if len(sys.argv) > 4 else 30.0   # the bank blends out over this after the curve's end (or up to the next curve)
# drop
def G(s):
    for (a, ga), (b, gb) in zip(grade, grade[1:]):
        if a <= s <= b:
            return (ga + (gb - ga) * (s - a) / (b - a)) / 100
    return grade[-1][1] / 100
drop = 0.0
n = 14500
for i in range(n):
    s = (i + 0.5) * 1450 / n
    g = G(s)
    drop += 1450 / n * g / math.sqrt(1 + g * g)
out = []
w = out.append
w("# DRAFT, ILLUSTRATIVE Whistler-like reconstruction (issue 26, item 5; written by")
w("# tools/whistler_like.py): NOT a survey of the")
w("# Whistler Sliding Centre.  Built from public figures only: the length (1,450 m), the")
w("# drop (152 m) and the number of curves (16) as the public descriptions give them, and")
w("# Turn 16 as the paper (Hubbard, \"Luge Track Safety\", Table 1) gives it: radius 38 m,")
w("# inside fillet 0.125 m, exit wall 1 m, the grade reverting to level there, and the")
w("# accident speed 39.81 m/s.  Everything else (the grade table, the other curves' radii,")
w("# lengths and directions, the 20 m transitions, the banks, walls and floor) is invented")
w("# to be plausible, and no result on this file is a statement about the real track.")
w("name: Whistler-like reconstruction (illustrative)")
w("state: illustrative reconstruction from public figures; not a survey")
w("sources:")
w("  - \"public descriptions of the Whistler Sliding Centre: about 1,450 m, 152 m of drop, 16 curves\"")
w("  - \"M. Hubbard, Luge Track Safety (the paper), Table 1: Turn 16 radius 38 m, fillet 0.125 m, exit wall 1 m\"")
w("  - \"Paper, Methods: accident speed 39.81 m/s at Turn 16\"")
w("  - \"illustrative: every other number, chosen to give those figures\"")
w("speeds:")
w("  design_max: 37.86     # m/s; 136.3 km/h, the design maximum (Coroner's report, quoted in the paper)")
w("  measured_max: 42.78   # m/s; the top speed reached by 2009 (Coroner's report, quoted in the paper)")
w("speed_model:")
w("  friction: 0.0042          # the measured runner friction doc/physics.md section 9 quotes (0.0042 +- 0.0009)")
w("  drag_area: %.3f           # m^2; illustrative: the 1-D model (section 9) then runs 40.8 m/s into Turn 16, 41.8 m/s at most" % drag)
w("  grip: [0.3, 0.5]          # the steered sled's mu_lat: doc/physics.md section 11's range (assumed)")
w("  grip_slip_speed: 0.1      # m/s; section 11's v_c (assumed)")
w("centreline:")
w("  start_speed: 4.0          # m/s after the push-off; illustrative")
w("  grade:                    # [station m, grade %%]; illustrative, %.1f m of drop to 1,450 m" % drop)
for s, g in grade:
    w("    - [%.1f, %.2f]" % (s, g))
w("  curves:                   # illustrative except Turn 16 (R 38 m: the paper's Table 1)")
for i, (s, L, R, d) in enumerate(curves):
    w("    - {start: %.1f, length: %.1f, radius: %.1f, direction: %s, transition: %.1f}   # curve %d" % (s, L, R, d, T, i + 1))
w("  # The surface, ILLUSTRATIVE: a 1.5 m floor; 10 cm fillets and 1.2 m walls in the")
w("  # straights; in each curve a 2 m bank on its outer side (real tracks: 1-3 m) with its")
w("  # wall 1 m above the arc, blending in over the entry transition, held to the curve's")
w("  # end and blending out over the next 30 m (or up to the next curve); Turn 16: a 3 m")
w("  # bank with its wall 3 m above the arc, the inside fillet 0.125 m, and the outer wall")
w("  # down to 1 m where its bank has")
w("  # blended out (the paper's exit wall).")
w("  floor_width: 1.5          # m; illustrative")
w("  cross_sections:           # illustrative")
fil = {'left': (0.10, 1.2), 'right': (0.10, 1.2)}
def sec(st, left, right, note=''):
    w("    - {station: %.1f, left: {corner_radius: %.3f, height: %.2f}, right: {corner_radius: %.3f, height: %.2f}}%s"
      % (st, left[0], left[1], right[0], right[1], note))
sec(0.0, fil['left'], fil['right'])
last_station = 0.0
for i, (s, L, R, d) in enumerate(curves):
    last = i == 15
    rb = RB16 if last else 2.0
    bank = (rb, rb + (WALL16 if last else 1.0))
    inner = (0.125, 1.2) if last else (0.10, 1.2)
    outer_side = 'left' if d == 'right' else 'right'
    def pair(o, inn):
        return (o, inn) if outer_side == 'left' else (inn, o)
    b0 = max(s - PRE, last_station)
    if b0 > last_station + 1e-9:
        sec(b0, *pair((0.10, 1.2), inner), note="   # curve %d: radius %g m, %s" % (i + 1, R, d))
    sec(s + T, *pair(bank, inner), note="" if b0 > last_station + 1e-9 else "   # curve %d: radius %g m, %s" % (i + 1, R, d))
    sec(s + L, *pair(bank, inner))
    nxt = curves[i + 1][0] if i + 1 < len(curves) else 1450.0
    out_end = min(s + L + BLEND, nxt - PRE if i + 1 < len(curves) else nxt)
    out_end = max(out_end, s + L + 5.0)
    end_outer = (0.10, 1.0) if last else (0.10, 1.2)
    sec(out_end, *pair(end_outer, (0.10, 1.2)))
    last_station = out_end
w("turns:")
w("  - name: \"16\"")
w("    sections:")
w("      - id: t16-exit-inside")
w("        side: right                # the inside of Turn 16 (a right curve)")
w("        station: 1430.0            # m; illustrative: where the draft's sled rides meet Turn 16's inside wall")
w("        turn_radius: 38.0          # m; the paper's Table 1")
w("        fillet_radius: 0.125       # m; the paper's Table 1")
w("        slope: 0.0                 # rad; the paper's Table 1 (estimated): level here")
w("        in_bend: true")
w("        exit_wall_height: 1.0      # m; the paper's Table 1 (estimated)")
w("        exit_wall_distance: 23.4   # m; the paper's Table 1")
w("        speed: 39.81               # m/s; the accident speed (the paper)")
open(sys.argv[7] if len(sys.argv) > 7 else 'doc/whistler-like-draft.yaml', 'w').write("\n".join(out) + "\n")
print("drop %.2f m" % drop)
