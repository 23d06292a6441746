name: bad scalars
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: abc
        fillet_radius:
        in_bend: yes
        exit_wall_height: 1.0m
        slope: 0x
      - id: b
        turn_radius: 38
        fillet_radius: 0.1
        in_bend: "true"
        exit_wall_height: 1_0
