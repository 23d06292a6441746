name: too steep
turns:
  - name: "1"
    sections:
      - {id: down, turn_radius: 38, fillet_radius: 0.1, slope: 0.5, in_bend: true, exit_wall_height: 1}
      - {id: up, turn_radius: 38, fillet_radius: 0.1, slope: -0.4, in_bend: true, exit_wall_height: 1}
