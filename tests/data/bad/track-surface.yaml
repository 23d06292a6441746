name: bad surface
centreline:
  start_speed: 4.0
  grade: [[0.0, 2.0], [100.0, 12.0]]
  floor_width: 1.4
  cross_sections:
    - {station: 10.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 5.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 150.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 40.0, left: {corner_radius: -0.1, height: 1.2}, right: {corner_radius: 12.0, height: 1.2}}
    - {station: 50.0, left: {corner_radius: 0.3, height: 0.2}, right: {corner_radius: 3.0, height: 1.0}}
    - {station: 60.0, left: {corner_radius: 0.1, height: 0}, right: {corner_radius: 0.1, hight: 1.2}}
    - {station: 70.0, left: {corner_radius: 0.1, height: 1.2}}
speed_model: {mass: 110, friction: 0.005, drag_area: 0.1}
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: 30.0
        fillet_radius: 0.1
        in_bend: true
        exit_wall_height: 1.5
