name: missing keys
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: 38.0
        fillet_radius: 0.1
        in_bend: true
        exit_wall_height: 1.0
      - id: b
        turn_radius: 38.0
        fillet_radius: 0.1
        in_bend: true
  - sections:
      - {id: c, turn_radius: 38, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1}
