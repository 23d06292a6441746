# Calibration on 2 splits (issue 17): no degree of freedom is left, so there are no
# standard errors; every report says n/a with the reason, JSON null (tests/cli_speed.sh).
# The centreline and sections of tracks/example-design.yaml, its first and last split.
name: two splits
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
  - {station: 1270.0, time: 53.245}
default_tolerances:     # illustrative build tolerances of a hand-maintained ice surface
  fillet_radius: 0.02   # m
  exit_wall_height: 0.05 # m
  speed: 0.5            # m/s
turns:
  - name: "1"
    sections:
      - id: t1-entry-inside
        station: 118.0              # m along the centreline; illustrative
        turn_radius: 25.0        # m; illustrative
        fillet_radius: 0.0       # square corner: no launch
        slope: 0.10              # rad; illustrative downhill
        in_bend: true
        exit_wall_height: 1.5    # m; illustrative
      - id: t1-exit-inside
        station: 160.0              # m along the centreline; illustrative
        turn_radius: 30.0        # m; illustrative
        fillet_radius: 0.10      # m; illustrative fillet at the inside wall of a bend
        slope: 0.08              # rad; illustrative
        in_bend: true
        exit_wall_height: 2.2    # m; illustrative
  - name: "S1"
    sections:
      - id: s1-left
        station: 320.0              # m along the centreline; illustrative
        turn_radius: 80.0        # m; a near-straight transition, illustrative
        fillet_radius: 0.10      # m; the FIBT 2007 straight fillet (16.14)
        slope: 0.12              # rad; illustrative steep straight
        in_bend: false
        exit_wall_height: 2.8    # m; illustrative
      - id: s1-right
        station: 340.0              # m along the centreline; illustrative
        turn_radius: 80.0        # m; illustrative
        fillet_radius: 0.15      # m; illustrative, larger than the FIBT 10 cm
        slope: 0.12              # rad; illustrative
        in_bend: false
        exit_wall_height: 1.2    # m; illustrative: too low for this speed
  - name: "2"
    sections:
      - id: t2-apex-inside
        station: 625.0              # m along the centreline; illustrative
        turn_radius: 15.0        # m; illustrative tight hairpin
        fillet_radius: 0.05      # m; illustrative
        slope: -0.05             # rad; illustrative slight uphill
        in_bend: true
        exit_wall_height: 3.0    # m; illustrative
      - id: t2-exit-inside
        station: 655.0              # m along the centreline; illustrative
        turn_radius: 18.0        # m; illustrative
        fillet_radius: 0.0       # square corner
        slope: -0.05             # rad; illustrative
        in_bend: true
        exit_wall_height: 1.0    # m; illustrative
  - name: "3"
    sections:
      - id: t3-exit-inside
        station: 1065.0             # m along the centreline; illustrative
        turn_radius: 50.0        # m; illustrative
        fillet_radius: 0.125     # m; illustrative: the Whistler fillet radius
        slope: 0.0               # rad; illustrative
        in_bend: true
        exit_wall_height: 1.0    # m; illustrative
        speed: 31.0              # m/s; illustrative local speed
  - name: "outrun"
    sections:
      - id: outrun-left
        station: 1310.0             # m along the centreline; illustrative
        turn_radius: 60.0        # m; illustrative
        fillet_radius: 0.10      # m; illustrative
        slope: -0.12             # rad; illustrative uphill braking stretch
        in_bend: false
        exit_wall_height: 2.5    # m; illustrative
        tolerances:
          turn_radius: 2.0       # m; illustrative survey uncertainty
          slope: 0.01            # rad; illustrative
