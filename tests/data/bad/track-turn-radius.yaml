name: turn radius range
turns:
  - name: "1"
    sections:
      - {id: tight, turn_radius: 0.5, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1}
      - {id: wide, turn_radius: 2000, fillet_radius: 0.1, in_bend: false, exit_wall_height: 1}
      - {id: negative, turn_radius: -38, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1}
