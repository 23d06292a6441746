name: [not, a, string]
speeds: fast
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: "38"
        fillet_radius: {value: 0.1}
        in_bend: 1
        exit_wall_height: [1.0]
        speed: 'abc'
