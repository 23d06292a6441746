name: a floor no sled fits
# narrower than TA_RIDE_MIN_FLOOR_WIDTH_M (0.2 m): at 1e-300 m the ride could not
# resolve the toes (no contact, then "airborne")
centreline:
  start_speed: 10.0
  grade: [[0.0, 5.0], [200.0, 5.0]]
  floor_width: 1e-300
  cross_sections:
    - {station: 0.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
speed_model: {mass: 110, friction: 0.005, drag_area: 0.1}
turns:
  - name: "1"
    sections:
      - {id: a, turn_radius: 30.0, fillet_radius: 0.1, in_bend: true, exit_wall_height: 1.5}
