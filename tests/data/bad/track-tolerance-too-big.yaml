name: tolerances larger than the values
default_tolerances: {fillet_radius: 0.2}
turns:
  - name: "1"
    sections:
      - id: small-fillet
        turn_radius: 38
        fillet_radius: 0.1
        in_bend: true
        exit_wall_height: 1
      - id: square
        turn_radius: 38
        fillet_radius: 0
        in_bend: true
        exit_wall_height: 1
      - id: own
        turn_radius: 38
        fillet_radius: 0.5
        in_bend: true
        exit_wall_height: 1
        speed: 30
        tolerances: {turn_radius: 38, exit_wall_height: 1.5, speed: 30}
