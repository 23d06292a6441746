# fillet radius larger than the turn radius
name: fillet too big
turns:
  - name: "16"
    sections:
      - id: exit-inside
        turn_radius: 38.0
        in_bend: true
        fillet_radius: 40
        exit_wall_height: 1.0
