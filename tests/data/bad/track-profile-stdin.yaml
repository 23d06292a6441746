# profile_file: '-' is not standard input (it once read stdin)
name: bad profile
turns:
  - name: "1"
    sections:
      - id: s
        turn_radius: 37.875
        in_bend: true
        exit_wall_height: 1.0
        profile_file: "-"
