name: bad grip
centreline:
  start_speed: 4.0
  grade: [[0.0, 2.0], [100.0, 12.0]]
speed_model:
  friction: 0.004
  drag_area: 0.1
  grip: 2.5
  grip_slip_speed: high
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: 30.0
        fillet_radius: 0.1
        in_bend: true
        exit_wall_height: 1.5
