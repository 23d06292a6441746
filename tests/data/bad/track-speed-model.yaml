name: bad speed model
centreline:
  start_speed: 4.0
  grade: [[0.0, 2.0], [100.0, 12.0]]
speed_model:
  mass: 0
  friction: [0.006, 0.003]
  drag_area: -0.1
  air_density: [1.2, 1.3, 1.4]
  drag: 0.1
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: 30.0
        fillet_radius: 0.1
        in_bend: true
        exit_wall_height: 1.5
