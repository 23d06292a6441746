name: duplicate ids
turns:
  - name: "15"
    sections:
      - {id: exit, turn_radius: 38, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1}
      - {id: entry, turn_radius: 38, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1}
  - name: "16"
    sections:
      - {id: exit, turn_radius: 38, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1}
