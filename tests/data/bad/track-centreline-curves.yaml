name: bad curves
centreline:
  start_speed: 4.0
  grade: [[0.0, 2.0], [100.0, 12.0], [300.0, 10.0]]
  curves:
    - {start: 10.0, length: 30.0, radius: 17.0, direction: left, transition: 16.0}
    - {start: 30.0, length: 20.0, radius: 20.0, direction: right}
    - {start: 60.0, length: 20.0, radius: 0.0, direction: right}
    - {start: 90.0, length: 20.0, radius: 20.0, direction: up}
    - {start: 290.0, length: 20.0, radius: 20.0, direction: left}
    - {start: -5.0, length: 0.0, radius: 20.0, direction: left, transition: -1.0}
    - {start: 120.0, length: 10.0, radius: 20.0, direction: left, banking: 30}
speed_model: {mass: 110, friction: 0.005, drag_area: 0.1}
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: 30.0
        fillet_radius: 0.1
        in_bend: true
        exit_wall_height: 1.5
