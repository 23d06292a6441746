name: aliases
turns:
  - name: "1"
    sections:
      - {id: a, turn_radius: &r 38, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1}
      - {id: b, turn_radius: *r, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1}
