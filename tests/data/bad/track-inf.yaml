name: infinite
speeds: {design_max: .inf, measured_max: 1e999}
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: -.inf
        fillet_radius: 0.1
        in_bend: true
        exit_wall_height: inf
