name: wall heights
turns:
  - name: "1"
    sections:
      - {id: zero, turn_radius: 38, fillet_radius: 0.1, in_bend: true, exit_wall_height: 0}
      - {id: negative, turn_radius: 38, fillet_radius: 0.1, in_bend: true, exit_wall_height: -1}
      - {id: tall, turn_radius: 38, fillet_radius: 0.1, in_bend: true, exit_wall_height: 25}
      - {id: far, turn_radius: 38, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1, exit_wall_distance: 0}
