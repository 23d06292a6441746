name: stations but no centreline
speed_model: {mass: 110, friction: 0.005, drag_area: 0.1}
timing: [{station: 20.0, time: 5.0}, {station: 40.0, time: 8.0}]
turns:
  - name: "1"
    sections:
      - id: a
        turn_radius: 30.0
        fillet_radius: 0.1
        in_bend: true
        exit_wall_height: 1.5
        station: 50.0
