# profile_file: an absolute path is not read (/etc/shadow once was, and its first line shown)
name: bad profile
turns:
  - name: "1"
    sections:
      - id: s
        turn_radius: 37.875
        in_bend: true
        exit_wall_height: 1.0
        profile_file: /etc/shadow
