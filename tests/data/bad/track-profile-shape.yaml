# a point that is not [y, z]
name: bad profile
turns:
  - name: "1"
    sections:
      - id: s
        turn_radius: 37.875
        in_bend: true
        exit_wall_height: 1.0
        profile:
          - [-0.3750, 0.0000]
          - [0.1, 0.2, 0.3]
          - 0.5
