# ILLUSTRATIVE Whistler-like reconstruction (issue 26, item 5; written by
# tools/whistler_like.py): NOT a survey of the Whistler Sliding Centre, and no result
# on this file is a statement about the real track.
#
# PUBLIC (and used): the length (about 1,450 m), the drop (152 m) and the number of
# curves (16) as the public descriptions of the track give them; Turn 16 as the paper
# (Hubbard, "Luge Track Safety") gives it: radius 38 m at the collision, inside fillet
# 0.125 m, outside exit wall 1 m ("estimated from photographs"), 23.4 m from the
# fillet, the floor level there (the average 0.105 downgrade reverts to uphill), the
# accident speed 39.81 m/s, the design maximum 37.86 m/s and the measured 42.78 m/s
# (the Coroner's report as the paper quotes it).
# PUBLIC (and not used): the paper's minimum radius of Turn 16, about 33 m (the curve
# here has 38 m throughout its constant part).  No split positions or split times
# were at hand in a public source, so the file has no `timing:`; the only speed on
# the line that is public is Turn 16's 39.81 m/s.
# INVENTED (illustrative, chosen to be plausible and to give the public figures):
# the grade table, the other 15 curves' radii, lengths, directions and positions,
# every transition, every bank, wall and floor width, the friction and drag area.
# Turn 16's exit is drawn as a designer would (the draft's was not: its 3 m bank
# blended out under a sled still high on it, which came down across the floor into
# the inside fillet at 10.9 deg): 45 m transitions, the bank's wall cut down to the
# paper's 1 m in the exit transition with the arc kept, the arc blended to a fillet
# once the sled is on the floor (below, and doc/physics.md section 11).
# What the file is for: an expert driver with no error (the steered sled's nominal)
# meets no fillet anywhere; the driver errors of rules/homologation.yaml meet
# Turn 16's inside exit fillet at 8 deg or more and fail it over the 1 m wall
# (tests/test_whistler_like.c; README.md gives the figures).
name: Whistler-like reconstruction (illustrative)
state: illustrative reconstruction from public figures; not a survey
sources:
  - "public descriptions of the Whistler Sliding Centre: about 1,450 m, 152 m of drop, 16 curves"
  - "M. Hubbard, Luge Track Safety (the paper), Table 1: Turn 16 radius 38 m at the collision, fillet 0.125 m, exit wall 1 m, 23.4 m; slope 0"
  - "Paper, Methods: accident speed 39.81 m/s at Turn 16; Coroner's report as quoted there: design 37.86 m/s, measured 42.78 m/s"
  - "no public split positions or times used (none at hand): no timing"
  - "illustrative: every other number (grades, the other curves, transitions, banks, walls, floor, friction, drag), chosen to give those figures"
speeds:
  design_max: 37.86     # m/s; public: 136.3 km/h, the design maximum (Coroner's report, quoted in the paper)
  measured_max: 42.78   # m/s; public: the top speed reached by 2009 (Coroner's report, quoted in the paper)
speed_model:
  friction: 0.0042          # the measured runner friction doc/physics.md section 9 quotes (0.0042 +- 0.0009)
  drag_area: 0.055           # m^2; illustrative, chosen so that the nominal sled runs 39.7 m/s at Turn 16's exit
  grip: [0.3, 0.5]          # the steered sled's mu_lat: doc/physics.md section 11's range (assumed)
  grip_slip_speed: 0.1      # m/s; section 11's v_c (assumed)
centreline:
  start_speed: 4.0          # m/s after the push-off; illustrative
  grade:                    # [station m, grade %]; illustrative; 152.0 m of drop to 1,450 m (public: 152 m)
    - [0.0, 3.92]
    - [30.0, 16.65]
    - [300.0, 14.69]
    - [700.0, 11.75]
    - [1000.0, 9.79]
    - [1250.0, 5.88]
    - [1330.0, 2.00]
    - [1400.0, 0.50]
    - [1425.0, 0.00]
    - [1450.0, -8.00]
  curves:                   # illustrative except Turn 16's radius (38 m: the paper's Table 1)
    - {start: 50.0, length: 67.5, radius: 40.0, direction: left, transition: 30.0}   # curve 1
    - {start: 132.8, length: 70.0, radius: 30.0, direction: right, transition: 30.0}   # curve 2
    - {start: 218.2, length: 67.5, radius: 35.0, direction: left, transition: 30.0}   # curve 3
    - {start: 301.0, length: 75.0, radius: 45.0, direction: right, transition: 30.0}   # curve 4
    - {start: 391.3, length: 67.5, radius: 30.0, direction: left, transition: 30.0}   # curve 5
    - {start: 474.2, length: 70.0, radius: 40.0, direction: right, transition: 30.0}   # curve 6
    - {start: 559.5, length: 77.5, radius: 30.0, direction: left, transition: 30.0}   # curve 7
    - {start: 652.3, length: 67.5, radius: 45.0, direction: right, transition: 30.0}   # curve 8
    - {start: 735.2, length: 67.5, radius: 40.0, direction: left, transition: 30.0}   # curve 9
    - {start: 818.0, length: 70.0, radius: 35.0, direction: right, transition: 30.0}   # curve 10
    - {start: 903.3, length: 72.5, radius: 50.0, direction: left, transition: 30.0}   # curve 11
    - {start: 991.2, length: 67.5, radius: 45.0, direction: right, transition: 30.0}   # curve 12
    - {start: 1074.0, length: 70.0, radius: 55.0, direction: left, transition: 30.0}   # curve 13
    - {start: 1159.3, length: 65.0, radius: 60.0, direction: right, transition: 30.0}   # curve 14
    - {start: 1239.7, length: 65.0, radius: 50.0, direction: left, transition: 30.0}   # curve 15
    - {start: 1320.0, length: 110.0, radius: 38.0, direction: right, transition: 45.0}   # curve 16
  # The surface, ILLUSTRATIVE: a 1.5 m floor; 10 cm fillets and 1.2 m walls on every
  # curve's inside; on each curve's outer side a 2.0 m bank (real tracks: 1-3 m), its
  # wall 1 m above the arc, starting to form 30 m before the curve and full at the end
  # of the entry transition, while the previous curve's bank on the other side blends
  # into this curve's inside fillet: a bank stays under the sled through its curve's
  # exit and the S-bend's crossing (a sled coming down off one bank rides up the next
  # one instead of crossing the floor into a fillet).  Turn 16 (the last curve, into
  # the finish): 45 m transitions, a 2.0 m bank with its wall 2 m above the arc; the
  # inside fillet 0.125 m (the paper) from the curve's entry to the finish; in the exit
  # the bank's wall is cut down to the paper's 1 m outside wall 20 m before the curve's
  # end (the arc kept under a sled still on it), and the arc blends to a 10 cm fillet
  # over the 18 m after that, the wall staying 1 m to the finish.
  floor_width: 1.5          # m; illustrative
  cross_sections:           # illustrative
    - {station: 0.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 20.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}   # curve 1: radius 40 m, left
    - {station: 80.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 87.5, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 102.8, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 2: radius 30 m, right
    - {station: 162.8, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 172.8, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 188.2, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 3: radius 35 m, left
    - {station: 248.2, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 255.7, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 271.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 4: radius 45 m, right
    - {station: 331.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 346.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 361.3, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 5: radius 30 m, left
    - {station: 421.3, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 428.8, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 444.2, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 6: radius 40 m, right
    - {station: 504.2, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 514.2, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 529.5, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 7: radius 30 m, left
    - {station: 589.5, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 607.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 622.3, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 8: radius 45 m, right
    - {station: 682.3, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 689.8, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 705.2, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 9: radius 40 m, left
    - {station: 765.2, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 772.7, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 788.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 10: radius 35 m, right
    - {station: 848.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 858.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 873.3, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 11: radius 50 m, left
    - {station: 933.3, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 945.8, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 961.2, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 12: radius 45 m, right
    - {station: 1021.2, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 1028.7, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 1044.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 13: radius 55 m, left
    - {station: 1104.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 1114.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 1129.3, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 14: radius 60 m, right
    - {station: 1189.3, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 1194.3, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 1209.7, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 15: radius 50 m, left
    - {station: 1269.7, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 1274.7, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 1290.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 16: radius 38 m, right
    - {station: 1365.0, left: {corner_radius: 2.000, height: 4.00}, right: {corner_radius: 0.125, height: 1.20}}
    - {station: 1385.0, left: {corner_radius: 2.000, height: 4.00}, right: {corner_radius: 0.125, height: 1.20}}
    - {station: 1410.0, left: {corner_radius: 2.000, height: 1.00}, right: {corner_radius: 0.125, height: 1.20}}   # Turn 16's exit: the bank cut down to the paper's 1 m outside wall
    - {station: 1428.0, left: {corner_radius: 0.100, height: 1.00}, right: {corner_radius: 0.125, height: 1.20}}
turns:
  - name: "16"
    sections:
      - id: t16-exit-inside
        side: right                # the inside of Turn 16 (a right curve)
        station: 1412.0            # m; illustrative: in Turn 16's exit transition, where the outside wall is down to 1 m;
                                   # it names the inside wall's fillet location (from Turn 16's entry to the finish)
        turn_radius: 94.2          # m; the surface's plan radius at the inside toe there (the paper's 38 m is the curve's)
        fillet_radius: 0.125       # m; the paper's Table 1
        slope: 0.0                 # rad; the paper's Table 1 (estimated): level here
        in_bend: true
        exit_wall_height: 1.0      # m; the paper's Table 1 (estimated from photographs)
        exit_wall_distance: 23.4   # m; the paper's Table 1
        speed: 39.81               # m/s; the accident speed (the paper)
