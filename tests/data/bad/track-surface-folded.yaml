name: a curve too tight for its cross-section
# the inside wall of curve 1 stands 1.5 + 1.0 = 2.5 m from the centreline, beyond
# its 2 m radius x cos(5 %): the surface would fold over itself (the ride's
# equations are singular where it does).  Curve 2 turns the other way and its
# inside, the right, has a 2 cm corner: 1.52 m < 2 m, no fold.
centreline:
  start_speed: 10.0
  grade: [[0.0, 5.0], [200.0, 5.0]]
  curves:
    - {start: 50.0, length: 30.0, radius: 2.0, direction: left}
    - {start: 100.0, length: 30.0, radius: 2.0, direction: right}
  floor_width: 3.0
  cross_sections:
    - {station: 0.0, left: {corner_radius: 1.0, height: 3}, right: {corner_radius: 0.0, height: 3}}
speed_model: {mass: 110, friction: 0.005, drag_area: 0.1}
turns:
  - name: "1"
    sections:
      - {id: a, turn_radius: 30.0, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}
