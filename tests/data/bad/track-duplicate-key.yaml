name: first
name: second
turns:
  - name: "1"
    sections:
      - {id: a, turn_radius: 38, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1, in_bend: false}
