# start_speed at or below the stopping speed 0.01 m/s (issue 17): a located input
# error from validate, speed and audit (tests/cli_speed.sh).
name: start too slow
centreline:
  start_speed: 0.005
  grade: [[0, -30], [100, -10]]
speed_model: {friction: 0.004, drag_area: 0.08}
turns:
  - name: "1"
    sections:
      - {id: s30, turn_radius: 40.0, fillet_radius: 0.0, in_bend: true, exit_wall_height: 1.5, station: 30.0}
