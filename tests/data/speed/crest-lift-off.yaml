# Lift-off on a crest (issue 17): 30% downhill, a sag to 0 over [200, 210] m, then
# 0 to 30% over only 3 m.  At 220 m the normal component g cos theta - v^2 theta'
# is about -9.6 g: the sled leaves the ice there.  The sag's 4.21 g is the largest
# load on the ice, below 4.5 g (tests/cli_speed.sh expects LIFT_OFF at 220 m, and
# no G_LOAD_EXCEEDED under 4.5 g).
name: crest lift-off
centreline:
  start_speed: 4.0
  grade: [[0, 30], [200, 30], [210, 0], [220, 0], [223, 30], [260, 30]]
speed_model: {friction: 0.004, drag_area: 0.08}
turns:
  - name: "1"
    sections:
      - {id: s1, turn_radius: 40.0, fillet_radius: 0.0, in_bend: true, exit_wall_height: 1.5, station: 100.0}
