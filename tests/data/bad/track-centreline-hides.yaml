# one bad curve must not hide the split and section-station errors behind it
# (once only the curve's error was reported, one run at a time)
name: bad curve and more
centreline:
  start_speed: 4.0
  grade: [[0.0, 2.0], [100.0, 12.0], [300.0, 10.0]]
  curves:
    - {start: 10.0, length: 30.0, radius: -5.0, direction: left}
speed_model: {mass: 110, friction: 0.005, drag_area: 0.1}
timing:
  - {station: 100.0, time: 10.0}
  - {station: 400.0, time: 20.0}
turns:
  - name: "1"
    sections:
      - id: a
        station: 500.0
        turn_radius: 30.0
        fillet_radius: 0.1
        in_bend: true
        exit_wall_height: 1.5
