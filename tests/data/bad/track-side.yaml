name: bad sides
turns:
  - name: "1"
    sections:
      - {id: a, turn_radius: 30.0, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5, side: inside}
      - {id: b, turn_radius: 30.0, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5, side: 1}
      - {id: c, turn_radius: 30.0, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5, side: [left]}
      - {id: d, turn_radius: 30.0, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5, side: Left}
