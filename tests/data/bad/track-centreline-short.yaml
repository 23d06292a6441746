name: one grade point
centreline:
  start_speed: 0.0
  grade: [[0.0, 2.0]]
speed_model: {friction: 0.005, drag_area: 0.1}
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: 30.0
        fillet_radius: 0.1
        in_bend: true
        exit_wall_height: 1.5
