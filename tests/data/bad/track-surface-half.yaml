name: bad surface, floor width alone
centreline:
  start_speed: 4.0
  grade: [[0.0, 2.0], [100.0, 12.0]]
  floor_width: 1.4
  cross_section: []
speed_model: {mass: 110, friction: 0.005, drag_area: 0.1}
turns:
  - name: "1"
    sections:
      - {id: a, turn_radius: 30.0, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}
