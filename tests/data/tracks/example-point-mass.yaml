# The example design (tracks/example-design.yaml) as it was drawn for the passive
# point mass, before its banks were redrawn for steered sleds (issue 26): 0.5 m
# banks, walls at the point mass's highest point plus 0.5 m, and three section
# stations where the point mass meets the walls.  Kept for the tests that
# reproduce findings on it (issue 24's contacts at named stations) and for the
# point mass's benchmarks.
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
  # The track surface for `trackaudit ride` (doc/physics.md section 10), ILLUSTRATIVE:
  # a 1.4 m floor; in the straights 10 cm fillets and 1.2 m walls on both sides; in
  # each curve a 0.5 m bank on its outer side that carries its sliders, its wall high
  # enough for the nominal ride, and a 10 cm fillet with a 1.2 m wall on its inner
  # side.  A bank blends in over its curve's entry transition; it is held 20 m past
  # the curve's end and blends out over the next 30 m where the straight is at least
  # 50 m long, else it is held until the next curve's entry transition (a passive
  # point mass leaves a curve high on its wall, and a bank that narrows under it
  # throws it off: `trackaudit ride` shows it).  Wall heights: the nominal ride's
  # highest point on each bank plus 0.5 m, at least 1.5 m.  Not a real design.
  floor_width: 1.4          # m; illustrative
  cross_sections:           # illustrative
    - {station: 0.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 60.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.10, height: 1.2}}   # curve 1: radius 40 m, left
    - {station: 70.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}
    - {station: 105.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}
    - {station: 110.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}   # curve 2: radius 28 m, right
    - {station: 122.0, left: {corner_radius: 0.5, height: 1.5}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 170.0, left: {corner_radius: 0.5, height: 1.5}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 200.0, left: {corner_radius: 0.5, height: 1.5}, right: {corner_radius: 0.10, height: 1.2}}   # curve 3: radius 60 m, left
    - {station: 210.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}
    - {station: 240.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}
    - {station: 260.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}
    - {station: 290.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.10, height: 1.2}}   # curve 4: radius 80 m, right
    - {station: 310.0, left: {corner_radius: 0.5, height: 3.5}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 370.0, left: {corner_radius: 0.5, height: 3.5}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 400.0, left: {corner_radius: 0.5, height: 3.5}, right: {corner_radius: 0.10, height: 1.2}}   # curve 5: radius 35 m, left
    - {station: 412.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.6}}
    - {station: 450.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.6}}
    - {station: 470.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.6}}   # curve 6: radius 32 m, right
    - {station: 480.0, left: {corner_radius: 0.5, height: 4.5}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 510.0, left: {corner_radius: 0.5, height: 4.5}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 530.0, left: {corner_radius: 0.5, height: 4.5}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 560.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 590.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.10, height: 1.2}}   # curve 7: radius 23 m, left
    - {station: 605.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 2.07}}
    - {station: 665.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 2.07}}
    - {station: 700.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 2.07}}   # curve 8: radius 40 m, right
    - {station: 710.0, left: {corner_radius: 0.5, height: 1.6}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 740.0, left: {corner_radius: 0.5, height: 1.6}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 760.0, left: {corner_radius: 0.5, height: 1.6}, right: {corner_radius: 0.10, height: 1.2}}   # curve 9: radius 32 m, left
    - {station: 772.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}
    - {station: 810.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}
    - {station: 830.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}   # curve 10: radius 26 m, right
    - {station: 844.0, left: {corner_radius: 0.5, height: 2.0}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 890.0, left: {corner_radius: 0.5, height: 2.0}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 910.0, left: {corner_radius: 0.5, height: 2.0}, right: {corner_radius: 0.10, height: 1.2}}   # curve 11: radius 35 m, left
    - {station: 920.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.9}}
    - {station: 955.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.9}}
    - {station: 975.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.9}}
    - {station: 1005.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 1020.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.10, height: 1.2}}   # curve 12: radius 50 m, right
    - {station: 1032.0, left: {corner_radius: 0.5, height: 1.5}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 1080.0, left: {corner_radius: 0.5, height: 1.5}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 1100.0, left: {corner_radius: 0.5, height: 1.5}, right: {corner_radius: 0.10, height: 1.2}}   # curve 13: radius 32 m, left
    - {station: 1110.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 2.2}}
    - {station: 1140.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 2.2}}
    - {station: 1150.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 2.2}}   # curve 14: radius 30 m, right
    - {station: 1160.0, left: {corner_radius: 0.5, height: 2.1}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 1195.0, left: {corner_radius: 0.5, height: 2.1}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 1205.0, left: {corner_radius: 0.5, height: 2.1}, right: {corner_radius: 0.10, height: 1.2}}   # curve 15: radius 45 m, left
    - {station: 1213.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}
    - {station: 1240.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}
    - {station: 1280.0, left: {corner_radius: 0.10, height: 1.2}, right: {corner_radius: 0.5, height: 1.5}}   # curve 16: radius 60 m, right
    - {station: 1290.0, left: {corner_radius: 0.5, height: 1.5}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 1330.0, left: {corner_radius: 0.5, height: 1.5}, right: {corner_radius: 0.10, height: 1.2}}
    - {station: 1340.0, left: {corner_radius: 0.5, height: 1.5}, right: {corner_radius: 0.0, height: 1.2}}   # the outrun's right wall squared off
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
        exit_wall_height: 1.5    # m; the opposite (right) wall, curve 1's bank
      - id: t1-exit-inside
        station: 160.0           # m along the centreline; in curve 2 (right), its inside wall
        turn_radius: 32.9        # m; the plan radius at the right toe: 1 / (1/28 m) + ... (the centreline's)
        fillet_radius: 0.10      # m; the cross-sections' 10 cm inside fillet
        slope: 0.125             # rad; the grade there
        in_bend: true
        exit_wall_height: 1.5    # m; the opposite (left) wall there
  - name: "S1"
    sections:
      - id: s1-left
        side: left                  # the left wall of the straight between curves 3 and 4
        station: 280.0              # m
        turn_radius: 1000.0      # m; a straight (the largest radius trackaudit takes)
        fillet_radius: 0.10      # m; the FIBT 2007 straight fillet (16.14)
        slope: 0.133             # rad
        in_bend: false
        exit_wall_height: 1.26   # m; the right wall, rising into curve 4's bank
      - id: s1-right
        side: right                 # the right wall after curve 4 (the outside of curve 5's entry)
        station: 375.0              # m
        turn_radius: 1000.0      # m; a straight
        fillet_radius: 0.10      # m
        slope: 0.13              # rad
        in_bend: false
        exit_wall_height: 3.5    # m; the left wall: curve 4's bank, built high
  - name: "2"
    sections:
      - id: t2-apex-inside
        station: 625.0              # m; in curve 7 (left, 23 m), its inside wall
        turn_radius: 22.3        # m; the plan radius at the left toe
        fillet_radius: 0.10      # m
        slope: -0.04             # rad; slight uphill
        in_bend: true
        exit_wall_height: 2.07   # m; the right wall, curve 7's bank
      - id: t2-exit-inside
        station: 720.0              # m; in curve 8 (right, 40 m), its inside wall
        turn_radius: 39.3        # m
        fillet_radius: 0.10      # m
        slope: 0.119             # rad
        in_bend: true
        exit_wall_height: 1.6    # m; the left wall, curve 8's bank
  - name: "3"
    sections:
      - id: t3-exit-inside
        station: 1065.0             # m; in curve 12 (right, 50 m), its inside wall
        turn_radius: 49.3        # m
        fillet_radius: 0.10      # m
        slope: 0.01              # rad
        in_bend: true
        exit_wall_height: 1.5    # m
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
        exit_wall_height: 1.5    # m
        tolerances:
          turn_radius: 10.0      # m; illustrative survey uncertainty
          slope: 0.01            # rad; illustrative
