# The load before a stop (issue 17): 15 m/s up a grade that eases from -30% to
# -10%; the load rises all the way to the stop at 44.9 m (cos theta there,
# 0.98 g), above the section's 0.96 g at 30 m (tests/cli_speed.sh).
name: stop load
centreline:
  start_speed: 15
  grade: [[0, -30], [100, -10]]
speed_model: {friction: 0.004, drag_area: 0.08}
turns:
  - name: "1"
    sections:
      - {id: s30, turn_radius: 40.0, fillet_radius: 0.0, in_bend: true, exit_wall_height: 1.5, station: 30.0}
