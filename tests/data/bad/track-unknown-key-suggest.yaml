name: typo
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: 38.0
        filet_radius: 0.1
        in_bend: true
        exit_wall_height: 1.0
