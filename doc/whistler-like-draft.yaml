# DRAFT, ILLUSTRATIVE Whistler-like reconstruction (issue 26, item 5; written by
# tools/whistler_like.py): NOT a survey of the
# Whistler Sliding Centre.  Built from public figures only: the length (1,450 m), the
# drop (152 m) and the number of curves (16) as the public descriptions give them, and
# Turn 16 as the paper (Hubbard, "Luge Track Safety", Table 1) gives it: radius 38 m,
# inside fillet 0.125 m, exit wall 1 m, the grade reverting to level there, and the
# accident speed 39.81 m/s.  Everything else (the grade table, the other curves' radii,
# lengths and directions, the 20 m transitions, the banks, walls and floor) is invented
# to be plausible, and no result on this file is a statement about the real track.
name: Whistler-like reconstruction (illustrative)
state: illustrative reconstruction from public figures; not a survey
sources:
  - "public descriptions of the Whistler Sliding Centre: about 1,450 m, 152 m of drop, 16 curves"
  - "M. Hubbard, Luge Track Safety (the paper), Table 1: Turn 16 radius 38 m, fillet 0.125 m, exit wall 1 m"
  - "Paper, Methods: accident speed 39.81 m/s at Turn 16"
  - "illustrative: every other number, chosen to give those figures"
speeds:
  design_max: 37.86     # m/s; 136.3 km/h, the design maximum (Coroner's report, quoted in the paper)
  measured_max: 42.78   # m/s; the top speed reached by 2009 (Coroner's report, quoted in the paper)
speed_model:
  friction: 0.0042          # the measured runner friction doc/physics.md section 9 quotes (0.0042 +- 0.0009)
  drag_area: 0.065           # m^2; illustrative: the 1-D model (section 9) then runs 40.8 m/s into Turn 16, 41.8 m/s at most
  grip: [0.3, 0.5]          # the steered sled's mu_lat: doc/physics.md section 11's range (assumed)
  grip_slip_speed: 0.1      # m/s; section 11's v_c (assumed)
centreline:
  start_speed: 4.0          # m/s after the push-off; illustrative
  grade:                    # [station m, grade %]; illustrative, 152.7 m of drop to 1,450 m
    - [0.0, 4.00]
    - [30.0, 17.00]
    - [300.0, 15.00]
    - [700.0, 12.00]
    - [1000.0, 10.00]
    - [1250.0, 6.00]
    - [1330.0, 1.00]
    - [1390.0, 0.00]
    - [1420.0, -4.00]
    - [1450.0, -8.00]
  curves:                   # illustrative except Turn 16 (R 38 m: the paper's Table 1)
    - {start: 60.0, length: 50.0, radius: 40.0, direction: left, transition: 20.0}   # curve 1
    - {start: 140.0, length: 60.0, radius: 30.0, direction: right, transition: 20.0}   # curve 2
    - {start: 230.0, length: 55.0, radius: 35.0, direction: left, transition: 20.0}   # curve 3
    - {start: 310.0, length: 70.0, radius: 45.0, direction: right, transition: 20.0}   # curve 4
    - {start: 410.0, length: 55.0, radius: 30.0, direction: left, transition: 20.0}   # curve 5
    - {start: 490.0, length: 60.0, radius: 40.0, direction: right, transition: 20.0}   # curve 6
    - {start: 580.0, length: 80.0, radius: 30.0, direction: left, transition: 20.0}   # curve 7
    - {start: 690.0, length: 55.0, radius: 45.0, direction: right, transition: 20.0}   # curve 8
    - {start: 775.0, length: 55.0, radius: 40.0, direction: left, transition: 20.0}   # curve 9
    - {start: 860.0, length: 60.0, radius: 35.0, direction: right, transition: 20.0}   # curve 10
    - {start: 950.0, length: 70.0, radius: 50.0, direction: left, transition: 20.0}   # curve 11
    - {start: 1045.0, length: 55.0, radius: 45.0, direction: right, transition: 20.0}   # curve 12
    - {start: 1125.0, length: 60.0, radius: 55.0, direction: left, transition: 20.0}   # curve 13
    - {start: 1210.0, length: 50.0, radius: 60.0, direction: right, transition: 20.0}   # curve 14
    - {start: 1280.0, length: 45.0, radius: 50.0, direction: left, transition: 20.0}   # curve 15
    - {start: 1345.0, length: 60.0, radius: 38.0, direction: right, transition: 20.0}   # curve 16
  # The surface, ILLUSTRATIVE: a 1.5 m floor; 10 cm fillets and 1.2 m walls in the
  # straights; in each curve a 2 m bank on its outer side (real tracks: 1-3 m) with its
  # wall 1 m above the arc, blending in over the entry transition, held to the curve's
  # end and blending out over the next 30 m (or up to the next curve); Turn 16: a 3 m
  # bank with its wall 3 m above the arc, the inside fillet 0.125 m, and the outer wall
  # down to 1 m where its bank has
  # blended out (the paper's exit wall).
  floor_width: 1.5          # m; illustrative
  cross_sections:           # illustrative
    - {station: 0.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 60.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}   # curve 1: radius 40 m, left
    - {station: 80.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 110.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 140.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 160.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 2: radius 30 m, right
    - {station: 200.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 230.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 250.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 3: radius 35 m, left
    - {station: 285.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 310.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 330.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 4: radius 45 m, right
    - {station: 380.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 410.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 430.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 5: radius 30 m, left
    - {station: 465.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 490.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 510.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 6: radius 40 m, right
    - {station: 550.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 580.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 600.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 7: radius 30 m, left
    - {station: 660.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 690.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 710.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 8: radius 45 m, right
    - {station: 745.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 775.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 795.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 9: radius 40 m, left
    - {station: 830.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 860.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 880.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 10: radius 35 m, right
    - {station: 920.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 950.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 970.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 11: radius 50 m, left
    - {station: 1020.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 1045.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 1065.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 12: radius 45 m, right
    - {station: 1100.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 1125.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 1145.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 13: radius 55 m, left
    - {station: 1185.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 1210.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 1230.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}   # curve 14: radius 60 m, right
    - {station: 1260.0, left: {corner_radius: 2.000, height: 3.00}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 1280.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 1300.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}   # curve 15: radius 50 m, left
    - {station: 1325.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 2.000, height: 3.00}}
    - {station: 1345.0, left: {corner_radius: 0.100, height: 1.20}, right: {corner_radius: 0.100, height: 1.20}}
    - {station: 1365.0, left: {corner_radius: 3.000, height: 6.00}, right: {corner_radius: 0.125, height: 1.20}}   # curve 16: radius 38 m, right
    - {station: 1405.0, left: {corner_radius: 3.000, height: 6.00}, right: {corner_radius: 0.125, height: 1.20}}
    - {station: 1435.0, left: {corner_radius: 0.100, height: 1.00}, right: {corner_radius: 0.100, height: 1.20}}
turns:
  - name: "16"
    sections:
      - id: t16-exit-inside
        side: right                # the inside of Turn 16 (a right curve)
        station: 1430.0            # m; illustrative: where the draft's sled rides meet Turn 16's inside wall
        turn_radius: 38.0          # m; the paper's Table 1
        fillet_radius: 0.125       # m; the paper's Table 1
        slope: 0.0                 # rad; the paper's Table 1 (estimated): level here
        in_bend: true
        exit_wall_height: 1.0      # m; the paper's Table 1 (estimated)
        exit_wall_distance: 23.4   # m; the paper's Table 1
        speed: 39.81               # m/s; the accident speed (the paper)
