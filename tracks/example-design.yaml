# ILLUSTRATIVE new track design for trying trackaudit.  No real track: every
# number below is illustrative, chosen to span the ranges designers meet
# (turn radius 15-80 m, fillet radius 0-0.15 m, slopes -0.12 to 0.12 rad,
# bends and straights) so that some sections pass and some fail.
name: Example Design (illustrative)
state: pre-homologation design review, illustrative only
sources:
  - "illustrative: invented for the trackaudit examples, not a real track"
speeds:
  design_max: 31.0      # m/s; illustrative design calculation
  measured_max: 33.5    # m/s; illustrative: ~8% above design, as tracks tend to run faster
# The centreline (issue 11): an ILLUSTRATIVE 16-curve luge track of 1,350 m and
# about 110 m of drop from the start to the finish line (station 1,270 m), then an
# uphill outrun.
# Stations in m along the centreline, grades in percent (downhill positive).
centreline:
  start_speed: 4.0          # m/s after the push-off; illustrative
  grade:                    # [station m, grade %]; illustrative
    - [0.0, 2.0]
    - [25.0, 14.0]
    - [150.0, 13.0]
    - [200.0, 11.0]
    - [300.0, 14.0]
    - [380.0, 13.0]
    - [450.0, 10.0]
    - [520.0, 12.0]
    - [590.0, -4.0]
    - [680.0, -4.0]
    - [720.0, 12.0]
    - [850.0, 14.0]
    - [950.0, 11.0]
    - [1040.0, 1.0]
    - [1100.0, 1.0]
    - [1150.0, 10.0]
    - [1270.0, 8.0]
    - [1290.0, -12.0]
    - [1350.0, -12.0]
  curves:                   # illustrative; transitions are clothoids inside the curve
    - {start: 60.0, length: 45.0, radius: 40.0, direction: left, transition: 10.0}
    - {start: 110.0, length: 60.0, radius: 28.0, direction: right, transition: 12.0}
    - {start: 200.0, length: 40.0, radius: 60.0, direction: left, transition: 10.0}
    - {start: 290.0, length: 80.0, radius: 80.0, direction: right, transition: 20.0}
    - {start: 400.0, length: 50.0, radius: 35.0, direction: left, transition: 12.0}
    - {start: 470.0, length: 40.0, radius: 32.0, direction: right, transition: 10.0}
    - {start: 590.0, length: 75.0, radius: 23.0, direction: left, transition: 15.0}
    - {start: 700.0, length: 40.0, radius: 40.0, direction: right, transition: 10.0}
    - {start: 760.0, length: 50.0, radius: 32.0, direction: left, transition: 12.0}
    - {start: 830.0, length: 60.0, radius: 26.0, direction: right, transition: 14.0}
    - {start: 910.0, length: 45.0, radius: 35.0, direction: left, transition: 10.0}
    - {start: 1020.0, length: 60.0, radius: 50.0, direction: right, transition: 12.0}
    - {start: 1100.0, length: 40.0, radius: 32.0, direction: left, transition: 10.0}
    - {start: 1150.0, length: 45.0, radius: 30.0, direction: right, transition: 10.0}
    - {start: 1205.0, length: 35.0, radius: 45.0, direction: left, transition: 8.0}
    - {start: 1280.0, length: 50.0, radius: 60.0, direction: right, transition: 10.0}
  # The track surface for `trackaudit ride` (doc/physics.md section 10), ILLUSTRATIVE,
  # drawn for steered sleds by tools/example_banks.py (which writes the list below):
  # a 1.4 m floor; in the straights 10 cm fillets and 1.2 m walls on both sides; in
  # each curve a bank on its outer side (corner radius 2.5 m below a 30 m curve
  # radius, 2.0 m below 45 m, else 1.5 m; its wall 1 m above the arc's top, curve 4's
  # 2 m) and a 10 cm fillet with a 1.2 m wall on its inner side.  A bank starts to
  # form 15 m before its curve and is full at the end of the entry transition; it is
  # held 10 m past the curve and blends out over the next 20 m, or on a shorter
  # straight is held until the next curve's bank starts to form.  The steered sled
  # with no driver error rides it to the finish (`trackaudit ride
  # tracks/example-design.yaml --rules homologation`).  Not a real design.
  # (Drawn for the passive point mass, with 0.5 m banks and walls at its highest
  # point plus 0.5 m, it is kept as tests/data/tracks/example-point-mass.yaml.)
  floor_width: 1.4          # m; illustrative
  cross_sections:           # illustrative
    - {station: 0.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 45.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 70.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2, height: 3}}   # curve 1: radius 40 m, left, from 60 m; its bank full
    - {station: 105.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2, height: 3}}
    - {station: 122.0, left: {corner_radius: 2.5, height: 3.5}, right: {corner_radius: 0.1, height: 1.2}}   # curve 2: radius 28 m, right, from 110 m; its bank full
    - {station: 185.0, left: {corner_radius: 2.5, height: 3.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 210.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 1.5, height: 2.5}}   # curve 3: radius 60 m, left, from 200 m; its bank full
    - {station: 250.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 1.5, height: 2.5}}
    - {station: 270.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 275.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 310.0, left: {corner_radius: 1.5, height: 3.5}, right: {corner_radius: 0.1, height: 1.2}}   # curve 4: radius 80 m, right, from 290 m; its bank full
    - {station: 385.0, left: {corner_radius: 1.5, height: 3.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 412.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2, height: 3}}   # curve 5: radius 35 m, left, from 400 m; its bank full
    - {station: 455.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2, height: 3}}
    - {station: 480.0, left: {corner_radius: 2, height: 3}, right: {corner_radius: 0.1, height: 1.2}}   # curve 6: radius 32 m, right, from 470 m; its bank full
    - {station: 520.0, left: {corner_radius: 2, height: 3}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 540.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 575.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 605.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2.5, height: 3.5}}   # curve 7: radius 23 m, left, from 590 m; its bank full
    - {station: 685.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2.5, height: 3.5}}
    - {station: 710.0, left: {corner_radius: 2, height: 3}, right: {corner_radius: 0.1, height: 1.2}}   # curve 8: radius 40 m, right, from 700 m; its bank full
    - {station: 745.0, left: {corner_radius: 2, height: 3}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 772.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2, height: 3}}   # curve 9: radius 32 m, left, from 760 m; its bank full
    - {station: 815.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2, height: 3}}
    - {station: 844.0, left: {corner_radius: 2.5, height: 3.5}, right: {corner_radius: 0.1, height: 1.2}}   # curve 10: radius 26 m, right, from 830 m; its bank full
    - {station: 895.0, left: {corner_radius: 2.5, height: 3.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 920.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2, height: 3}}   # curve 11: radius 35 m, left, from 910 m; its bank full
    - {station: 965.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2, height: 3}}
    - {station: 985.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 1005.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 1032.0, left: {corner_radius: 1.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}   # curve 12: radius 50 m, right, from 1020 m; its bank full
    - {station: 1085.0, left: {corner_radius: 1.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 1110.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2, height: 3}}   # curve 13: radius 32 m, left, from 1100 m; its bank full
    - {station: 1140.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 2, height: 3}}
    - {station: 1160.0, left: {corner_radius: 2, height: 3}, right: {corner_radius: 0.1, height: 1.2}}   # curve 14: radius 30 m, right, from 1150 m; its bank full
    - {station: 1195.0, left: {corner_radius: 2, height: 3}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 1213.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 1.5, height: 2.5}}   # curve 15: radius 45 m, left, from 1205 m; its bank full
    - {station: 1265.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 1.5, height: 2.5}}
    - {station: 1290.0, left: {corner_radius: 1.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}   # curve 16: radius 60 m, right, from 1280 m; its bank full
    - {station: 1340.0, left: {corner_radius: 1.5, height: 2.5}, right: {corner_radius: 0, height: 1.2}}   # the outrun's right wall squared off
speed_model:                # a luge single: sled and slider
  mass: 110                 # kg; illustrative
  friction: [0.0033, 0.0051]  # 0.0042 +- 0.0009, the radar study of doc/physics.md section 9
  drag_area: [0.06, 0.12]   # m^2, C_d A; illustrative range for a luge slider
  air_density: 1.2          # kg/m^3
# ILLUSTRATIVE split times, NOT measurements: the model's prediction at friction
# 0.0045 and drag area 0.085 m^2 plus Gaussian noise (sd 0.01 s, seed 11), made by
# tools/example_splits.py.  `trackaudit calibrate` should recover those two values.
timing:
  - {station: 100.0, time: 11.440}
  - {station: 250.0, time: 19.215}
  - {station: 400.0, time: 25.054}
  - {station: 560.0, time: 30.389}
  - {station: 720.0, time: 35.909}
  - {station: 900.0, time: 41.929}
  - {station: 1080.0, time: 47.392}
  - {station: 1270.0, time: 53.245}
default_tolerances:     # illustrative build tolerances of a hand-maintained ice surface
  fillet_radius: 0.02   # m
  exit_wall_height: 0.05 # m
  speed: 0.5            # m/s
# The sections name fillet locations of the surface above (the cross-sections are
# the track: every value a section declares must agree with them at its station;
# trackaudit says where it does not).  Under rules with entry_angles: computed the
# audit judges every fillet location of the surface, named here or not.
turns:
  - name: "1"
    sections:
      - id: t1-entry-inside
        station: 80.0            # m along the centreline; in curve 1 (left, 40 m), its inside wall
        turn_radius: 39.3        # m; the plan radius at the left toe (40 m less half the 1.4 m floor)
        fillet_radius: 0.10      # m; the cross-sections' 10 cm inside fillet
        slope: 0.135             # rad; the grade there
        in_bend: true
        exit_wall_height: 3.0    # m; the opposite (right) wall, curve 1's bank
      - id: t1-exit-inside
        station: 160.0           # m along the centreline; in curve 2 (right), its inside wall
        turn_radius: 32.9        # m; the plan radius at the right toe: 1 / (1/28 m) + ... (the centreline's)
        fillet_radius: 0.10      # m; the cross-sections' 10 cm inside fillet
        slope: 0.125             # rad; the grade there
        in_bend: true
        exit_wall_height: 3.5    # m; the opposite (left) wall there, curve 2's bank
  - name: "S1"
    sections:
      - id: s1-left
        side: left                  # the left wall of the straight between curves 3 and 4
        station: 272.0              # m
        turn_radius: 1000.0      # m; a straight (the largest radius trackaudit takes)
        fillet_radius: 0.10      # m; the FIBT 2007 straight fillet (16.14)
        slope: 0.133             # rad
        in_bend: false
        exit_wall_height: 1.2    # m; the right wall of the straight
      - id: s1-right
        side: right                 # the right wall after curve 4 (the outside of curve 5's entry)
        station: 375.0              # m
        turn_radius: 1000.0      # m; a straight
        fillet_radius: 0.10      # m
        slope: 0.13              # rad
        in_bend: false
        exit_wall_height: 3.5    # m; the left wall: curve 4's bank, built high, held to curve 5's entry
  - name: "2"
    sections:
      - id: t2-apex-inside
        station: 625.0              # m; in curve 7 (left, 23 m), its inside wall
        turn_radius: 22.3        # m; the plan radius at the left toe
        fillet_radius: 0.10      # m
        slope: -0.04             # rad; slight uphill
        in_bend: true
        exit_wall_height: 3.5    # m; the right wall, curve 7's bank
      - id: t2-exit-inside
        station: 720.0              # m; in curve 8 (right, 40 m), its inside wall
        turn_radius: 39.3        # m
        fillet_radius: 0.10      # m
        slope: 0.119             # rad
        in_bend: true
        exit_wall_height: 3.0    # m; the left wall, curve 8's bank
  - name: "3"
    sections:
      - id: t3-exit-inside
        station: 1065.0             # m; in curve 12 (right, 50 m), its inside wall
        turn_radius: 49.3        # m
        fillet_radius: 0.10      # m
        slope: 0.01              # rad
        in_bend: true
        exit_wall_height: 2.5    # m; the left wall, curve 12's bank
        speed: 31.0              # m/s; illustrative local speed
  - name: "outrun"
    sections:
      - id: outrun-right
        side: right                 # the right wall after the last curve
        station: 1345.0             # m
        turn_radius: 990.0       # m; a straight (1000 m, the largest radius, less the tolerance below)
        fillet_radius: 0.0       # square corner: the surface's right wall squared off from 1340 m
        slope: -0.12             # rad; uphill braking stretch
        in_bend: false
        exit_wall_height: 2.5    # m; the left wall, curve 16's bank held to the end
        tolerances:
          turn_radius: 10.0      # m; illustrative survey uncertainty
          slope: 0.01            # rad; illustrative
