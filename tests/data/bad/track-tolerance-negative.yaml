name: negative tolerances
default_tolerances:
  fillet_radius: -0.025
  sped: 1
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: 38
        fillet_radius: 0.1
        in_bend: true
        exit_wall_height: 1
        tolerances: {turn_radius: -1, slope: -0.01}
