# A sled that stops: 200 m downhill at 10%, then an uphill outrun of 20% that is
# longer than the speed lasts (tests/cli_speed.sh expects stopped_at_m, exit 0).
name: stops in the outrun
centreline:
  start_speed: 4.0
  grade: [[0.0, 10.0], [200.0, 10.0], [210.0, -20.0], [500.0, -20.0]]
speed_model: {mass: 110, friction: 0.005, drag_area: 0.1}
turns:
  - name: "outrun"
    sections:
      - {id: early, turn_radius: 60.0, fillet_radius: 0.1, in_bend: false, exit_wall_height: 1.5, station: 150.0}
      - {id: beyond, turn_radius: 60.0, fillet_radius: 0.1, in_bend: false, exit_wall_height: 1.5, station: 450.0}
