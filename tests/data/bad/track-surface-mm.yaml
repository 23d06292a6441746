name: cross-sections 1 mm apart
# 100.001 after 100 is 1 mm (0.000999... in binary): accepted; 100.0009 is not, and
# the message says 100.0009, not 100.001
centreline:
  start_speed: 15.0
  grade: [[0.0, 5.0], [300.0, 5.0]]
  curves:
    - {start: 20.0, length: 200.0, radius: 25.0, direction: left, transition: 5}
  floor_width: 1.4
  cross_sections:
    - {station: 0.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 10}}
    - {station: 100.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 10}}
    - {station: 100.0009, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 10, height: 10}}
    - {station: 150.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 10, height: 10}}
    - {station: 150.001, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.0, height: 0.5}}
    - {station: 160.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.0, height: 0.5}}
    - {station: 160.001, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.0, height: 0.5}}
speed_model: {mass: 110, friction: 0.005, drag_area: 0.1}
turns:
  - name: "1"
    sections:
      - {id: a, turn_radius: 30.0, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}
