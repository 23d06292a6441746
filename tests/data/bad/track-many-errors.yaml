name: many errors
speeds: {measured_max: 99}
turns:
  - name: "16"
    sections:
      - id: a
        turn_radius: 38
        fillet_radius: 0.125
        slope: 1.0
        in_bend: maybe
        exit_wall_height: -2
        wall_distance: 23.4
      - id: a
        turn_radius: 38
        fillet_radius: 0.125
        in_bend: true
