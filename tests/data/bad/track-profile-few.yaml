# a profile of 5 points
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
          - [-0.3500, 0.0000]
          - [-0.3250, 0.0000]
          - [-0.3000, 0.0000]
          - [-0.2750, 0.0000]
