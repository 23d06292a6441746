# Calibration that cannot converge: the splits of tracks/example-design.yaml made
# 20% faster, faster than friction 0 allows (tests/cli_speed.sh expects exit 3).
name: too fast to fit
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
  - {station: 100.0, time: 9.152}
  - {station: 250.0, time: 15.372}
  - {station: 400.0, time: 20.043}
  - {station: 560.0, time: 24.311}
  - {station: 720.0, time: 28.727}
  - {station: 900.0, time: 33.543}
  - {station: 1080.0, time: 37.914}
  - {station: 1270.0, time: 42.596}
turns:
  - name: "1"
    sections:
      - {id: a, turn_radius: 30.0, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5, station: 500.0}
