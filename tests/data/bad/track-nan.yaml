name: not a number
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: .nan
        fillet_radius: nan
        in_bend: true
        exit_wall_height: .NaN
